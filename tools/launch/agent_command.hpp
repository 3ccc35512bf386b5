// --agent-cmd ID=COMMAND: a program of the user's own in place of swarm-agent
// for one agent (e.g. examples/python_follower.py). The command is split at
// whitespace (no shell: the program is the launcher's direct child, so its
// stop signal and PR_SET_PDEATHSIG reach it) and gets swarm-agent's
// arguments appended: --id ID --scenario ... --formation ... --lcm-url ...
// --mode ... --duration ... --publish-report FILE.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace swarm::launch {

/// {agent id: argv prefix} from "ID=COMMAND" items. Throws std::invalid_argument
/// with the offending item when one has no "=", no valid id, an empty command,
/// an id given twice, or an id not in `agent_ids`.
std::map<int, std::vector<std::string>> parseAgentCommands(const std::vector<std::string>& items,
                                                           const std::vector<int>& agent_ids);

}  // namespace swarm::launch
