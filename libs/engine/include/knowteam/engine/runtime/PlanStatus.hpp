#pragma once

namespace knowteam::engine {

// Execution state of a running plan or behaviour (thesis §3.1.1, §3.1.3).
enum class PlanStatus { Waiting, Running, Success, Failed };

const char* toString(PlanStatus status);

}  // namespace knowteam::engine
