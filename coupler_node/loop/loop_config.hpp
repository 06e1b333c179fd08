#pragma once
// [coupler] keys (common/config/coupler_section.hpp) -> the loop's and the mapping's options.
#include "common/config/coupler_section.hpp"
#include "coupler_node/loop/coupling_loop.hpp"

namespace aero::coupler {

LoopOptions loop_options(const config::CouplerSection& c);
MappingOptions mapping_options(const config::CouplerSection& c);

}  // namespace aero::coupler
