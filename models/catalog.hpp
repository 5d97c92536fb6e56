// The models rumex-gen knows. Add a model here and in catalog.cpp, then build
// the regenerate target.
#pragma once

#include "rumex/gen/model_catalog.hpp"

namespace rumex::models {

rumex::gen::ModelCatalog catalog();

}  // namespace rumex::models
