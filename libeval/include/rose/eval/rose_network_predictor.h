#pragma once

// A predictor around a RoSe network in memory (rose-train's validation scores the network it is
// training): the padding, input convention and crop of the rose: predictor, `iterations` test
// iterations, no gradients. The network should be in eval mode. `enhance` runs AFEM (not when its
// weights are initial: module_provenance.h).

#include <memory>

#include "rose/eval/predictor.h"

namespace rose::model {
class RoseNetworkImpl;
}

namespace rose::eval {

std::unique_ptr<Predictor> make_rose_network_predictor(
    std::shared_ptr<model::RoseNetworkImpl> network, int iterations, bool enhance = true);

}  // namespace rose::eval
