// Support shared by the command-line tools of examples/: option parsing with clear usage
// errors, a small JSON writer, and the exit-code convention
//   0 success, 1 usage or input error, 2 no solution within the limits.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef SMT_TOOL_H
#define SMT_TOOL_H

#include <CGAL/Surface_map_topology/exceptions.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace smt_tool {

enum Exit_code { success = 0, input_error = 1, no_solution = 2 };

/// A command line that cannot be understood; the tool prints the message and a hint.
struct Usage_error : std::runtime_error {
  explicit Usage_error(const std::string& what) : std::runtime_error(what) {}
};

/// Parses `--name value`, `--name` (flags) and positional arguments. Options must be declared,
/// so that a misspelt option is an error instead of being ignored.
class Arguments {
public:
  /// `flags`: options without value; `valued`: options with one value; `multi`: options with
  /// a fixed number of values (for example {"--landmarks", 2}).
  Arguments(int argc, char** argv, const std::set<std::string>& flags, const std::set<std::string>& valued,
            const std::map<std::string, int>& multi = {}) {
    for(int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if(a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.'))) {
        if(flags.count(a)) {
          flags_.insert(a);
        } else if(valued.count(a)) {
          if(i + 1 >= argc) throw Usage_error("option " + a + " needs a value");
          values_[a] = {argv[++i]};
        } else if(multi.count(a)) {
          const int k = multi.at(a);
          if(i + k >= argc) throw Usage_error("option " + a + " needs " + std::to_string(k) + " values");
          std::vector<std::string> v;
          for(int j = 0; j < k; ++j) v.push_back(argv[++i]);
          values_[a] = v;
        } else {
          throw Usage_error("unknown option " + a);
        }
      } else {
        positional_.push_back(a);
      }
    }
  }

  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string value(const std::string& name, const std::string& fallback = std::string()) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second.front();
  }
  const std::vector<std::string>& values(const std::string& name) const { return values_.at(name); }
  const std::vector<std::string>& positional() const { return positional_; }

  double number(const std::string& name, double fallback) const {
    if(!has(name)) return fallback;
    const std::string s = value(name);
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    if(s.empty() || end != s.c_str() + s.size() || !std::isfinite(x))
      throw Usage_error("option " + name + " expects a number, found '" + s + "'");
    return x;
  }
  long integer(const std::string& name, long fallback) const {
    if(!has(name)) return fallback;
    const std::string s = value(name);
    char* end = nullptr;
    const long x = std::strtol(s.c_str(), &end, 10);
    if(s.empty() || end != s.c_str() + s.size()) throw Usage_error("option " + name + " expects an integer, found '" + s + "'");
    return x;
  }

private:
  std::set<std::string> flags_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

inline std::string json_escape(const std::string& s) {
  std::ostringstream o;
  for(unsigned char c : s) {
    switch(c) {
    case '"': o << "\\\""; break;
    case '\\': o << "\\\\"; break;
    case '\n': o << "\\n"; break;
    case '\t': o << "\\t"; break;
    default:
      if(c < 0x20)
        o << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
      else
        o << c;
    }
  }
  return o.str();
}

/// One JSON object, written in insertion order. Values are given as raw JSON or typed.
class Json_object {
public:
  Json_object& raw(const std::string& key, const std::string& json) {
    items_.emplace_back(key, json);
    return *this;
  }
  Json_object& add(const std::string& key, const std::string& value) { return raw(key, "\"" + json_escape(value) + "\""); }
  Json_object& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  Json_object& add(const std::string& key, bool value) { return raw(key, value ? "true" : "false"); }
  template <class Number, class = std::enable_if_t<std::is_arithmetic<Number>::value>>
  Json_object& add(const std::string& key, Number value) {
    return raw(key, number(value));
  }
  template <class Number>
  Json_object& add_array(const std::string& key, const std::vector<Number>& values) {
    std::string s = "[";
    for(std::size_t i = 0; i < values.size(); ++i) s += (i ? "," : "") + number(values[i]);
    return raw(key, s + "]");
  }
  /// Appends all members of another JSON object (given as text, "{...}").
  Json_object& merge(const std::string& object) {
    const std::size_t open = object.find('{'), close = object.rfind('}');
    if(open != std::string::npos && close != std::string::npos && close > open + 1)
      merged_.push_back(object.substr(open + 1, close - open - 1));
    return *this;
  }
  std::string str() const {
    std::string s = "{";
    for(std::size_t i = 0; i < items_.size(); ++i)
      s += (i ? "," : "") + std::string("\"") + json_escape(items_[i].first) + "\":" + items_[i].second;
    for(std::size_t i = 0; i < merged_.size(); ++i) s += (items_.empty() && i == 0 ? "" : ",") + merged_[i];
    return s + "}";
  }

  template <class Number>
  static std::string number(Number value) {
    if constexpr(std::is_floating_point<Number>::value) {
      if(!std::isfinite(value)) return "null";
      std::ostringstream o;
      o << std::setprecision(12) << value;
      return o.str();
    } else {
      return std::to_string(value);
    }
  }

private:
  std::vector<std::pair<std::string, std::string>> items_;
  std::vector<std::string> merged_;
};

/// The output files of one run: each file is registered before it is written, and unless the
/// run calls `commit()`, all of them are removed when the object goes out of scope (for example
/// when a later output fails), so that a failed run leaves no partial output.
class Output_files {
public:
  Output_files() = default;
  Output_files(const Output_files&) = delete;
  Output_files& operator=(const Output_files&) = delete;
  ~Output_files() {
    if(committed_) return;
    for(auto it = written_.rbegin(); it != written_.rend(); ++it) std::remove(it->c_str());
  }
  /// Records a file the run is about to write.
  void add(const std::string& path) { written_.push_back(path); }
  /// All outputs were written: keep them.
  void commit() { committed_ = true; }

private:
  std::vector<std::string> written_;
  bool committed_ = false;
};

/// Runs a tool's body and turns errors into messages and exit codes: usage errors and input
/// errors exit with 1, everything the body returns is passed through.
inline int run(const std::string& tool, const std::string& usage, const std::function<int()>& body) {
  try {
    return body();
  } catch(const Usage_error& e) {
    std::cerr << tool << ": " << e.what() << "\n" << usage << std::endl;
    return input_error;
  } catch(const CGAL::Surface_map_topology::Error& e) {
    std::cerr << tool << ": error: " << e.what() << std::endl;
    return input_error;
  } catch(const std::exception& e) {
    std::cerr << tool << ": error: " << e.what() << std::endl;
    return input_error;
  }
}

} // namespace smt_tool

#endif // SMT_TOOL_H
