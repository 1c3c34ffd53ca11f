// `previs console --set "U.S=V[,U.S=V...]"`: the one-shot writes of DMX slots, parsed with each
// number's range checked here (the universe count is the server's to check).
#pragma once

#include <string>
#include <vector>

#include "previs/core/result.hpp"

namespace previs::control {

struct SlotWrite {
    int universe = 0, slot = 0, value = 0;
};

// The writes in order; "--set: ..." naming the item that is wrong.
Result<std::vector<SlotWrite>> parse_slot_writes(const std::string& text);

}  // namespace previs::control
