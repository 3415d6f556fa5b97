#include <fmt/format.h>

#include "cli/evaluation.hpp"

namespace hardpoint::cli {

study::RunEvaluation start_evaluation(const study::StudyProblem&, std::size_t threads) {
  return {nullptr, true, fmt::format("{} threads", threads)};
}

}  // namespace hardpoint::cli
