#include <fmt/format.h>

#include "cli/evaluation.hpp"

namespace hardpoint::cli {

study::RunEvaluation start_evaluation(const study::StudyProblem&, std::size_t threads, std::uint64_t) {
  return {nullptr, true, fmt::format("{} threads", threads), nullptr, 1};
}

}  // namespace hardpoint::cli
