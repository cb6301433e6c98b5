// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Replays inputs through the fuzz harnesses without libFuzzer, for builds with another compiler
// (the CI's g++): every harness is compiled into this one translation unit under its own name,
// and CTest runs each on its corpus and on its reproducers in crashes/, so that a bug the fuzzer
// once found stays fixed in every build (see CMakeLists.txt in this folder).
//
//   fuzz_replay <harness> <file or folder>...
//   fuzz_replay --expect <reader> <message> <file>
//
// The second form checks a bad input of a reader that no command-line tool reads (a .lem file
// set, an empty .mat matrix): the reader must throw a package error whose message contains
// <message>. Readers: lem (IO::read_lem), matrix (IO::read_matrix), mesh
// (IO::read_surface_mesh into a CGAL::Surface_mesh, triangulated).
//
// A folder stands for the regular files in it (sorted by name). Each input is fed to the
// harness once; a harness failure aborts (SMT_FUZZ_CHECK, a CGAL assertion: this program is
// built without NDEBUG), another exception type is reported with the input's name, and an
// input that runs longer than SMT_FUZZ_REPLAY_HANG seconds (default 60, a hang, not a timing
// measurement) aborts the run naming it. Exit status 0 when every input was handled.
#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

#define LLVMFuzzerTestOneInput smt_replay_mesh_off
#include "fuzz_mesh_off.cpp"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput smt_replay_mesh_obj
#include "fuzz_mesh_obj.cpp"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput smt_replay_mesh_ply
#include "fuzz_mesh_ply.cpp"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput smt_replay_indexed_mesh
#include "fuzz_indexed_mesh.cpp"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput smt_replay_vtpm
#include "fuzz_vtpm.cpp"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput smt_replay_landmarks
#include "fuzz_landmarks.cpp"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput smt_replay_matrix
#include "fuzz_matrix.cpp"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput smt_replay_inp
#include "fuzz_inp.cpp"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput smt_replay_lem
#include "fuzz_lem.cpp"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput smt_replay_embedding_json
#include "fuzz_embedding_json.cpp"
#undef LLVMFuzzerTestOneInput

namespace {

using Harness = int (*)(const uint8_t*, size_t);

struct Named_harness {
  const char* name;
  Harness run;
};

const Named_harness harnesses[] = {
    {"fuzz_mesh_off", smt_replay_mesh_off},   {"fuzz_mesh_obj", smt_replay_mesh_obj},
    {"fuzz_mesh_ply", smt_replay_mesh_ply},   {"fuzz_indexed_mesh", smt_replay_indexed_mesh},
    {"fuzz_vtpm", smt_replay_vtpm},
    {"fuzz_landmarks", smt_replay_landmarks}, {"fuzz_matrix", smt_replay_matrix},
    {"fuzz_inp", smt_replay_inp},             {"fuzz_lem", smt_replay_lem},
    {"fuzz_embedding_json", smt_replay_embedding_json}};

// The input being replayed, for the hang handler (async-signal-safe: a fixed buffer and write()).
char current_input[4096] = "";

extern "C" void on_hang(int) {
  const char prefix[] = "fuzz_replay: input runs too long (hang?): ";
  ssize_t ignored = ::write(2, prefix, sizeof(prefix) - 1);
  ignored = ::write(2, current_input, std::strlen(current_input));
  ignored = ::write(2, "\n", 1);
  (void)ignored;
  std::_Exit(3);
}

std::vector<std::filesystem::path> inputs_of(const std::filesystem::path& p) {
  std::vector<std::filesystem::path> files;
  if(std::filesystem::is_directory(p)) {
    for(const auto& e : std::filesystem::directory_iterator(p))
      if(e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(p);
  }
  return files;
}

// Runs `read` on `file`; 0 if it throws a package error containing `message`.
template <class Read>
int expect_error(const char* reader, const std::string& message, const std::string& file, Read&& read) {
  try {
    read(file);
  } catch(const CGAL::Surface_map_topology::Error& e) {
    if(std::string(e.what()).find(message) != std::string::npos) {
      std::printf("%s %s: refused as expected: %s\n", reader, file.c_str(), e.what());
      return 0;
    }
    std::fprintf(stderr, "fuzz_replay: %s %s: the message\n  %s\ndoes not contain\n  %s\n", reader, file.c_str(),
                 e.what(), message.c_str());
    return 1;
  }
  std::fprintf(stderr, "fuzz_replay: %s accepted %s, expected the error '%s'\n", reader, file.c_str(), message.c_str());
  return 1;
}

int expect_mode(const std::string& reader, const std::string& message, const std::string& file) {
  namespace SMT = CGAL::Surface_map_topology;
  if(reader == "lem") return expect_error("lem", message, file, [](const std::string& f) { SMT::IO::read_lem(f); });
  if(reader == "matrix") return expect_error("matrix", message, file, [](const std::string& f) { SMT::IO::read_matrix(f); });
  if(reader == "mesh")
    return expect_error("mesh", message, file, [](const std::string& f) {
      smt_fuzz::Fuzz_mesh m;
      SMT::IO::read_surface_mesh(f, m, true);
    });
  std::fprintf(stderr, "fuzz_replay: unknown reader '%s' (lem, matrix, mesh)\n", reader.c_str());
  return 1;
}

} // namespace

int main(int argc, char** argv) {
  if(argc == 5 && std::strcmp(argv[1], "--expect") == 0) return expect_mode(argv[2], argv[3], argv[4]);
  if(argc < 3) {
    std::fprintf(stderr, "usage: %s <harness> <file or folder>...\nharnesses:", argv[0]);
    for(const auto& h : harnesses) std::fprintf(stderr, " %s", h.name);
    std::fprintf(stderr, "\n");
    return 1;
  }
  Harness run = nullptr;
  for(const auto& h : harnesses)
    if(std::strcmp(h.name, argv[1]) == 0) run = h.run;
  if(!run) {
    std::fprintf(stderr, "fuzz_replay: unknown harness '%s'\n", argv[1]);
    return 1;
  }
  const char* hang = std::getenv("SMT_FUZZ_REPLAY_HANG");
  const unsigned hang_seconds = hang ? static_cast<unsigned>(std::strtoul(hang, nullptr, 10)) : 60u;
  std::signal(SIGALRM, on_hang);
  std::size_t count = 0;
  for(int a = 2; a < argc; ++a) {
    if(!std::filesystem::exists(argv[a])) {
      std::fprintf(stderr, "fuzz_replay: no such file or folder: %s\n", argv[a]);
      return 1;
    }
    for(const auto& file : inputs_of(argv[a])) {
      std::ifstream in(file, std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if(!in.eof() && in.fail()) {
        std::fprintf(stderr, "fuzz_replay: cannot read %s\n", file.c_str());
        return 1;
      }
      std::snprintf(current_input, sizeof(current_input), "%s", file.c_str());
      std::printf("%s\n", file.c_str());
      std::fflush(stdout);
      ::alarm(hang_seconds);
      try {
        run(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
      } catch(const std::exception& e) {
        std::fprintf(stderr, "fuzz_replay: %s: %s escaped the harness: %s\n", argv[1], file.c_str(), e.what());
        return 2;
      } catch(...) {
        std::fprintf(stderr, "fuzz_replay: %s: %s: a non-standard exception escaped the harness\n", argv[1], file.c_str());
        return 2;
      }
      ::alarm(0);
      ++count;
    }
  }
  std::printf("%s: %zu inputs replayed without a failure\n", argv[1], count);
  return 0;
}
