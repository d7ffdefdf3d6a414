#include "ExitStatus.hpp"

#include <cstring>
#include <sys/wait.h>

namespace knowteam::launch {

ExitStatus ExitStatus::fromWait(int waitStatus) {
  if (WIFSIGNALED(waitStatus)) {
    return {Kind::killed, WTERMSIG(waitStatus), static_cast<bool>(WCOREDUMP(waitStatus))};
  }
  return exited(WEXITSTATUS(waitStatus));
}

std::string ExitStatus::describe() const {
  switch (kind) {
    case Kind::exited:
      return "exited with status " + std::to_string(value);
    case Kind::killed: {
      const char* name = ::sigabbrev_np(value);
      std::string text = "killed by signal " + std::to_string(value);
      if (name != nullptr) {
        text += std::string(" (SIG") + name + ")";
      }
      return coreDumped ? text + ", core dumped" : text;
    }
    case Kind::notStarted:
      return "could not be started";
    case Kind::unknown:
      break;
  }
  return "ended with an unknown status";
}

}  // namespace knowteam::launch
