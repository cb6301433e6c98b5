// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Sparse Cholesky factorization A = P^T L L^T P of a symmetric positive definite matrix by the
// multifrontal supernodal method (Duff and Reid 1983; Liu 1992), for the mesh Laplacians of the
// harmonic cohomology basis (thesis 5.4.3) and the normal equations of the harmonic
// interpolation (5.4.5). Eigen's SimplicialLDLT/LLT eliminate one column at a time with scalar
// loops; here columns with the same sparsity below the diagonal are grouped into supernodes
// whose elimination is a dense Cholesky, a dense triangular solve and a dense rank update
// (Eigen's blocked kernels), which is several times faster on meshes of 10^4-10^5 vertices.
// The ordering is Eigen's approximate minimum degree followed by a postorder of the
// elimination tree (same fill, contiguous subtrees), so that small supernodes can be merged
// with their parent (relaxed amalgamation, Ashcraft and Grimes 1989). Deterministic: the same
// matrix gives the same factor bit for bit.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_SUPERNODAL_CHOLESKY_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_SUPERNODAL_CHOLESKY_H

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/OrderingMethods>
#include <Eigen/Sparse>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace internal {

/// Multifrontal supernodal sparse Cholesky factorization of a symmetric positive definite
/// matrix. `compute(A)` reads the lower triangle of A (column-major, both triangles may be
/// stored); `info()` is `Eigen::NumericalIssue` if a pivot is not positive (A not positive
/// definite), and `solve(B)` returns A^{-1} B for any number of columns.
class Supernodal_cholesky {
public:
  using Matrix = Eigen::SparseMatrix<double>;

  Supernodal_cholesky() = default;
  explicit Supernodal_cholesky(const Matrix& a) { compute(a); }

  /// Factorizes `a`; returns `info() == Eigen::Success`.
  bool compute(const Matrix& a) {
    info_ = Eigen::InvalidInput;
    n_ = static_cast<int>(a.rows());
    if(a.rows() != a.cols()) return false;
    if(n_ == 0) {
      perm_.clear(), inverse_.clear(), first_.assign(1, 0), parent_.clear(), row_start_.assign(1, 0), rows_.clear();
      value_start_.assign(1, 0), values_.clear();
      return (info_ = Eigen::Success) == Eigen::Success;
    }
    order(a);
    const Lower_pattern c = permuted_lower(a);
    std::vector<int> parent = elimination_tree(c);
    find_supernodes(c, parent);
    info_ = factorize(c) ? Eigen::Success : Eigen::NumericalIssue;
    return info_ == Eigen::Success;
  }

  Eigen::ComputationInfo info() const { return info_; }
  /// Entries of L on and below the diagonal, explicit zeros of merged supernodes included
  /// (the dense blocks also store the unused upper triangles of their diagonal blocks).
  std::size_t factor_entries() const {
    std::size_t entries = 0;
    for(int s = 0; s < supernodes(); ++s) {
      const std::size_t k = static_cast<std::size_t>(first_[s + 1] - first_[s]);
      entries += k * static_cast<std::size_t>(row_count(s)) - k * (k - 1) / 2;
    }
    return entries;
  }
  int supernodes() const { return static_cast<int>(first_.size()) - 1; }

  /// A^{-1} b, one column per right-hand side. \pre `info() == Eigen::Success`.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const {
    using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const Eigen::Index r = b.cols();
    Rows x(n_, r);
    for(int k = 0; k < n_; ++k) x.row(k) = b.row(perm_[k]);
    Rows gathered;
    for(int s = 0; s < supernodes(); ++s) { // forward: L y = P b
      const int f = first_[s], k = first_[s + 1] - f, below = row_count(s) - k;
      const auto block = factor_block(s);
      auto xs = x.middleRows(f, k);
      block.topRows(k).triangularView<Eigen::Lower>().solveInPlace(xs);
      if(below == 0) continue;
      gathered.noalias() = block.bottomRows(below) * xs;
      const int* rows = &rows_[row_start_[s] + k];
      for(int i = 0; i < below; ++i) x.row(rows[i]) -= gathered.row(i);
    }
    for(int s = supernodes() - 1; s >= 0; --s) { // backward: L^T z = y
      const int f = first_[s], k = first_[s + 1] - f, below = row_count(s) - k;
      const auto block = factor_block(s);
      auto xs = x.middleRows(f, k);
      if(below > 0) {
        gathered.resize(below, r);
        const int* rows = &rows_[row_start_[s] + k];
        for(int i = 0; i < below; ++i) gathered.row(i) = x.row(rows[i]);
        xs.noalias() -= block.bottomRows(below).transpose() * gathered;
      }
      block.topRows(k).triangularView<Eigen::Lower>().transpose().solveInPlace(xs);
    }
    Eigen::MatrixXd result(n_, r);
    for(int k = 0; k < n_; ++k) result.row(perm_[k]) = x.row(k);
    return result;
  }

private:
  // Lower triangle of P A P^T, compressed by columns (row indices unsorted).
  struct Lower_pattern {
    std::vector<int> start, row;
    std::vector<double> value;
  };

  int row_count(int s) const { return row_start_[s + 1] - row_start_[s]; }
  Eigen::Map<const Eigen::MatrixXd> factor_block(int s) const {
    return Eigen::Map<const Eigen::MatrixXd>(values_.data() + value_start_[s], row_count(s), first_[s + 1] - first_[s]);
  }

  // perm_[k] = original index of the k-th pivot: approximate minimum degree, then the
  // postorder of the elimination tree of the reordered matrix (same fill).
  void order(const Matrix& a) {
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> amd;
    Eigen::AMDOrdering<int>()(a, amd);
    perm_.assign(amd.indices().data(), amd.indices().data() + n_);
    set_inverse();
    const std::vector<int> parent = elimination_tree(permuted_lower(a));
    std::vector<int> child_start(n_ + 2, 0), children(n_), post;
    for(int j = 0; j < n_; ++j) ++child_start[parent[j] + 2]; // parent -1 (a root) counts at 1
    for(int j = 0; j <= n_; ++j) child_start[j + 1] += child_start[j];
    {
      std::vector<int> at(child_start.begin(), child_start.end() - 1);
      for(int j = 0; j < n_; ++j) children[at[parent[j] + 1]++] = j;
    }
    post.reserve(n_);
    std::vector<std::pair<int, int>> stack; // (node, next child position)
    stack.reserve(n_);
    for(int p = child_start[0]; p < child_start[1]; ++p) { // roots, in increasing order
      stack.emplace_back(children[p], child_start[children[p] + 1]);
      while(!stack.empty()) {
        auto& [node, next] = stack.back();
        if(next < child_start[node + 2]) {
          const int c = children[next++];
          stack.emplace_back(c, child_start[c + 1]);
        } else {
          post.push_back(node);
          stack.pop_back();
        }
      }
    }
    std::vector<int> composed(n_);
    for(int k = 0; k < n_; ++k) composed[k] = perm_[post[k]];
    perm_ = std::move(composed);
    set_inverse();
  }

  void set_inverse() {
    inverse_.assign(n_, 0);
    for(int k = 0; k < n_; ++k) inverse_[perm_[k]] = k;
  }

  Lower_pattern permuted_lower(const Matrix& a) const {
    Lower_pattern c;
    c.start.assign(n_ + 1, 0);
    for(int j = 0; j < n_; ++j)
      for(Matrix::InnerIterator it(a, j); it; ++it)
        if(it.row() >= j) ++c.start[std::min(inverse_[it.row()], inverse_[j]) + 1];
    for(int j = 0; j < n_; ++j) c.start[j + 1] += c.start[j];
    c.row.resize(c.start[n_]);
    c.value.resize(c.start[n_]);
    std::vector<int> at(c.start.begin(), c.start.end() - 1);
    for(int j = 0; j < n_; ++j)
      for(Matrix::InnerIterator it(a, j); it; ++it)
        if(it.row() >= j) {
          const int r = inverse_[it.row()], q = inverse_[j];
          const int column = std::min(r, q);
          c.row[at[column]] = std::max(r, q);
          c.value[at[column]++] = it.value();
        }
    return c;
  }

  // Rows of the strict lower triangle, listed per row: the columns j < i with c_ij != 0.
  static void transpose_pattern(const Lower_pattern& c, int n, std::vector<int>& start, std::vector<int>& column) {
    start.assign(n + 1, 0);
    for(int j = 0; j < n; ++j)
      for(int p = c.start[j]; p < c.start[j + 1]; ++p)
        if(c.row[p] > j) ++start[c.row[p] + 1];
    for(int i = 0; i < n; ++i) start[i + 1] += start[i];
    column.resize(start[n]);
    std::vector<int> at(start.begin(), start.end() - 1);
    for(int j = 0; j < n; ++j)
      for(int p = c.start[j]; p < c.start[j + 1]; ++p)
        if(c.row[p] > j) column[at[c.row[p]]++] = j;
  }

  // Elimination tree (Liu's algorithm with path compression); parent -1 at roots.
  std::vector<int> elimination_tree(const Lower_pattern& c) const {
    std::vector<int> start, column;
    transpose_pattern(c, n_, start, column);
    std::vector<int> parent(n_, -1), ancestor(n_, -1);
    for(int k = 0; k < n_; ++k)
      for(int p = start[k]; p < start[k + 1]; ++p)
        for(int i = column[p]; i != -1 && i != k;) {
          const int next = ancestor[i];
          ancestor[i] = k;
          if(next == -1) parent[i] = k;
          i = next;
        }
    return parent;
  }

  // Column counts of L (diagonal included) by row subtrees: row i of L is the union of the
  // etree paths from each j with c_ij != 0 up to i.
  std::vector<int> column_counts(const Lower_pattern& c, const std::vector<int>& parent) const {
    std::vector<int> start, column, count(n_, 1), mark(n_, -1);
    transpose_pattern(c, n_, start, column);
    for(int i = 0; i < n_; ++i) {
      mark[i] = i;
      for(int p = start[i]; p < start[i + 1]; ++p)
        for(int j = column[p]; mark[j] != i; j = parent[j]) {
          mark[j] = i;
          ++count[j];
        }
    }
    return count;
  }

  // Fundamental supernodes (j + 1 = parent(j) with one entry less), then relaxed amalgamation
  // of a supernode with its parent when that parent starts right after it: always for up to
  // 4 columns, and for larger ones while the explicit zeros stay a small fraction (the
  // thresholds of CHOLMOD's defaults). Then the row structure of every supernode.
  void find_supernodes(const Lower_pattern& c, const std::vector<int>& parent) {
    const std::vector<int> count = column_counts(c, parent);
    // Fundamental chains.
    std::vector<int> first{0};
    for(int j = 1; j < n_; ++j)
      if(!(parent[j - 1] == j && count[j - 1] == count[j] + 1)) first.push_back(j);
    first.push_back(n_);
    // Amalgamation, scanning from the last supernode down: `first` only loses boundaries.
    // Merged supernode [f, l): rows = (l - f) + count[l - 1] - 1; zeros are counted exactly.
    std::vector<char> keep(first.size(), 1);
    std::vector<double> zeros(first.size(), 0.0);
    std::vector<int> end(first.size());
    for(std::size_t s = 0; s + 1 < first.size(); ++s) end[s] = first[s + 1];
    for(std::size_t s = first.size() - 2; s >= 1; --s) {
      // Try to merge supernode s - 1 (columns [first[s-1], first[s])) into the supernode
      // starting at first[s] (whose end may already have grown).
      const int f = first[s - 1], mid = first[s], l = end[s];
      if(parent[mid - 1] != mid) continue;
      const double m = (l - f) + count[l - 1] - 1; // rows of the merged block
      double z = zeros[s];
      for(int j = f; j < mid; ++j) z += (m - (j - f)) - count[j];
      const double k = l - f, total = k * m - k * (k - 1) / 2;
      const bool merge = k <= 4 || (k <= 16 && z <= 0.8 * total) || (k <= 48 && z <= 0.1 * total) || z <= 0.05 * total;
      if(!merge) continue;
      keep[s] = 0;
      end[s - 1] = l;
      zeros[s - 1] = z; // the zeros of the columns of s are the same in the merged block
    }
    first_.clear();
    for(std::size_t s = 0; s + 1 < first.size(); ++s)
      if(keep[s]) first_.push_back(first[s]);
    first_.push_back(n_);
    build_row_structure(c);
  }

  void build_row_structure(const Lower_pattern& c) {
    const int supernode_count = supernodes();
    std::vector<int> of(n_);
    for(int s = 0; s < supernode_count; ++s)
      for(int j = first_[s]; j < first_[s + 1]; ++j) of[j] = s;
    row_start_.assign(1, 0);
    rows_.clear();
    parent_.assign(supernode_count, -1);
    std::vector<int> mark(n_, -1), below;
    std::vector<std::vector<int>> children(supernode_count);
    for(int s = 0; s < supernode_count; ++s) {
      const int f = first_[s], l = first_[s + 1];
      below.clear();
      auto add = [&](int i) {
        if(i >= l && mark[i] != s) {
          mark[i] = s;
          below.push_back(i);
        }
      };
      for(int j = f; j < l; ++j)
        for(int p = c.start[j]; p < c.start[j + 1]; ++p) add(c.row[p]);
      for(int child : children[s]) {
        const int kc = first_[child + 1] - first_[child];
        for(int p = row_start_[child] + kc; p < row_start_[child + 1]; ++p) add(rows_[p]);
      }
      std::sort(below.begin(), below.end());
      for(int j = f; j < l; ++j) rows_.push_back(j);
      rows_.insert(rows_.end(), below.begin(), below.end());
      row_start_.push_back(static_cast<int>(rows_.size()));
      if(!below.empty()) {
        parent_[s] = of[below.front()];
        children[parent_[s]].push_back(s);
      }
    }
    value_start_.assign(supernode_count + 1, 0);
    for(int s = 0; s < supernode_count; ++s)
      value_start_[s + 1] = value_start_[s] + static_cast<std::size_t>(row_count(s)) * (first_[s + 1] - first_[s]);
  }

  // Multifrontal numeric factorization in increasing supernode order. The supernodes follow
  // a postorder of the elimination tree, so the update matrices of a supernode's children are
  // the topmost ones of a stack when it is reached; one front buffer and one stack are reused
  // (fresh large allocations would cost a page fault per page).
  bool factorize(const Lower_pattern& c) {
    const int supernode_count = supernodes();
    values_.resize(value_start_[supernode_count]);
    std::size_t largest = 0;
    for(int s = 0; s < supernode_count; ++s) largest = std::max<std::size_t>(largest, row_count(s));
    std::vector<double> front_buffer(largest * largest), stack;
    stack.reserve(4 * largest * largest);
    std::vector<int> stacked; // supernodes whose update matrices are on the stack, bottom first
    std::vector<int> local(n_, -1);
    for(int s = 0; s < supernode_count; ++s) {
      const int f = first_[s], k = first_[s + 1] - f, m = row_count(s);
      const int* rows = &rows_[row_start_[s]];
      for(int i = 0; i < m; ++i) local[rows[i]] = i;
      Eigen::Map<Eigen::MatrixXd> front(front_buffer.data(), m, m);
      front.setZero();
      for(int j = f; j < f + k; ++j)
        for(int p = c.start[j]; p < c.start[j + 1]; ++p) front(local[c.row[p]], j - f) += c.value[p];
      while(!stacked.empty() && parent_[stacked.back()] == s) { // extend-add, lower triangles
        const int child = stacked.back(), kc = first_[child + 1] - first_[child];
        const int mc = row_count(child) - kc;
        const int* crow = &rows_[row_start_[child] + kc];
        const double* u = stack.data() + stack.size() - static_cast<std::size_t>(mc) * mc;
        for(int b = 0; b < mc; ++b) {
          const int lb = local[crow[b]];
          double* column = &front(0, lb);
          for(int a = b; a < mc; ++a) column[local[crow[a]]] += u[static_cast<std::size_t>(b) * mc + a];
        }
        stack.resize(stack.size() - static_cast<std::size_t>(mc) * mc);
        stacked.pop_back();
      }
      auto diagonal = front.topLeftCorner(k, k);
      if(Eigen::internal::llt_inplace<double, Eigen::Lower>::blocked(diagonal) != -1 ||
         !diagonal.diagonal().allFinite())
        return false;
      if(m > k) {
        auto off = front.bottomLeftCorner(m - k, k);
        diagonal.template triangularView<Eigen::Lower>().transpose().template solveInPlace<Eigen::OnTheRight>(off);
        auto schur = front.bottomRightCorner(m - k, m - k);
        schur.template selfadjointView<Eigen::Lower>().rankUpdate(off, -1.0);
        const std::size_t at = stack.size();
        stack.resize(at + static_cast<std::size_t>(m - k) * (m - k));
        Eigen::Map<Eigen::MatrixXd>(stack.data() + at, m - k, m - k) = schur;
        stacked.push_back(s);
      }
      Eigen::Map<Eigen::MatrixXd>(values_.data() + value_start_[s], m, k) = front.leftCols(k);
    }
    return true;
  }

  int n_ = 0;
  Eigen::ComputationInfo info_ = Eigen::InvalidInput;
  std::vector<int> perm_, inverse_;
  std::vector<int> first_, parent_, row_start_, rows_;
  std::vector<std::size_t> value_start_;
  std::vector<double> values_;
};

/// Solves A X = B for a symmetric positive definite A (lower triangle read) by the supernodal
/// factorization; when a pivot is not positive (A only semi-definite, or rounding), falls back
/// to Eigen's SimplicialLDLT, which the callers used before. Returns false if that fails too or
/// the solution is not finite. Adds the seconds of the factorization and of the solve.
inline bool solve_positive_definite(const Eigen::SparseMatrix<double>& a, const Eigen::MatrixXd& b, Eigen::MatrixXd& x,
                                    double& factorization_s, double& solve_s) {
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const auto t0 = Clock::now();
  const Supernodal_cholesky supernodal(a);
  if(supernodal.info() == Eigen::Success) {
    factorization_s += since(t0);
    const auto t1 = Clock::now();
    x = supernodal.solve(b);
    solve_s += since(t1);
    return x.allFinite();
  }
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(a);
  factorization_s += since(t0);
  if(ldlt.info() != Eigen::Success) return false;
  const auto t1 = Clock::now();
  x = ldlt.solve(b);
  solve_s += since(t1);
  return ldlt.info() == Eigen::Success && x.allFinite();
}

} // namespace internal
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_SUPERNODAL_CHOLESKY_H
