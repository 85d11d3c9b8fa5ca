#pragma once

// The backends, each defined in its own .cpp (the only files that include NLopt or Ipopt).
#include <memory>

#include "optimizers/optimizer.hpp"

namespace tandem {

[[nodiscard]] std::unique_ptr<Optimizer> make_nlopt_optimizer();
[[nodiscard]] std::unique_ptr<Optimizer> make_ipopt_optimizer();

}  // namespace tandem
