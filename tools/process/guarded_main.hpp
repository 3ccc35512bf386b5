// A program's main around its doMain: an exception that escapes becomes one
// line "<program>: <what>" on stderr and the program's error exit code,
// instead of std::terminate's abort (and a core dump) with the reason lost.
#pragma once

#include <exception>
#include <iostream>

namespace swarm::process {

inline int guardedMain(const char* program, int error_exit_code, int (*do_main)(int, char**), int argc, char** argv) {
  try {
    return do_main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return error_exit_code;
  }
}

}  // namespace swarm::process
