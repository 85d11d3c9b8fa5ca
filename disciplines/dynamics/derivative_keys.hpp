#pragma once

// Moved to disciplines/common/ (issue 20 item 6); this forward stays until the derivatives
// discipline and its test include the new path.
#include "disciplines/common/derivative_keys.hpp"
