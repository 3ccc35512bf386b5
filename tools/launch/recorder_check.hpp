// Checks, before any process starts, that the run's recorder can be given the
// queue it needs: it must be an executable that the dynamic linker would load
// with the very liblcm the project links (bridge/lcm_tools.hpp), because the
// queue shim (lcm_queue_shim.c) is built against that library and overrides
// its lcm_subscribe. PyPI's lcm-logger (a Python script over LCM 1.5's own
// bundled library) or a statically linked logger would run with LCM's
// 30-message queues and silently drop bursts from the log.
#pragma once

#include <string>

namespace swarm::launch {

struct RecorderCheck {
  std::string problem;       // "" when the recorder is usable; otherwise why not
  std::string liblcm_loaded; // the liblcm the dynamic linker resolves for it ("" if none)
};

/// `recorder`: absolute path of the logger; `liblcm`: the library the project
/// links; `shim`: the queue shim to preload. Runs the dynamic linker in trace
/// mode on `recorder` (LD_TRACE_LOADED_OBJECTS, what ldd does) and compares
/// the resolved liblcm by real path.
RecorderCheck checkRecorder(const std::string& recorder, const std::string& liblcm, const std::string& shim);

/// The project's recorder (swarm-record): executable, and it loads `liblcm`
/// (it needs no shim: it sets its own queues).
RecorderCheck checkProjectRecorder(const std::string& recorder, const std::string& liblcm);

}  // namespace swarm::launch
