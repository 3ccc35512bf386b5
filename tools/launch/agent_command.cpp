#include "agent_command.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace swarm::launch {

std::map<int, std::vector<std::string>> parseAgentCommands(const std::vector<std::string>& items,
                                                           const std::vector<int>& agent_ids) {
  std::map<int, std::vector<std::string>> out;
  for (const std::string& item : items) {
    const auto bad = [&](const std::string& why) {
      return std::invalid_argument("--agent-cmd \"" + item + "\": " + why + " (expected ID=COMMAND, e.g. 4=\"" +
                                   "build/bin/swarm-python examples/python_follower.py\")");
    };
    const size_t eq = item.find('=');
    if (eq == std::string::npos) throw bad("no '='");
    const std::string id_text = item.substr(0, eq);
    if (id_text.empty() || !std::all_of(id_text.begin(), id_text.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
        id_text.size() > 6)
      throw bad("'" + id_text + "' is not an agent id");
    const int id = std::stoi(id_text);
    if (std::find(agent_ids.begin(), agent_ids.end(), id) == agent_ids.end())
      throw bad("agent " + id_text + " is not in this run");
    std::vector<std::string> argv;
    std::istringstream words(item.substr(eq + 1));
    for (std::string w; words >> w;) argv.push_back(w);
    if (argv.empty()) throw bad("empty command");
    if (!out.emplace(id, argv).second) throw bad("agent " + id_text + " given twice");
  }
  return out;
}

}  // namespace swarm::launch
