#pragma once
// The subcommands of biofsi; each returns the process exit code.
#include "app/command_line.hpp"

namespace biofsi::app {

namespace exit_code {
inline constexpr int done = 0;
inline constexpr int failed = 1;       // an error while running (I/O, ...)
inline constexpr int bad_input = 2;    // command line or scene; nothing was written
inline constexpr int unstable = 3;     // the run stopped unstable; what it wrote is kept
inline constexpr int interrupted = 4;  // SIGINT/SIGTERM: stopped after a whole step, outputs closed
}  // namespace exit_code

int run_command(const CommandLine& cl);           // run.cpp
int describe_command(const CommandLine& cl);      // commands.cpp
int keys_command();                               // commands.cpp
int cilium_command(const CommandLine& cl);        // cilium_run.cpp
int cilium_keys_command();                        // commands.cpp
int ctc_command(const CommandLine& cl);           // ctc_run.cpp
int ctc_describe_command(const CommandLine& cl);  // ctc_describe.cpp
int ctc_keys_command();                           // commands.cpp
int dispatch(const CommandLine& cl);              // commands.cpp

}  // namespace biofsi::app
