// cairn reinforce: networks of Bernoulli semilinear units trained by REINFORCE (Williams 1992), parameter codecs,
// and the local learner of Peng & Bhanu (1998): one small network per k-means region of the inputs.
#pragma once

#include "cairn/reinforce/codec.hpp"
#include "cairn/reinforce/network.hpp"
#include "cairn/reinforce/update.hpp"
#include "cairn/reinforce/local_learner.hpp"
#include "cairn/reinforce/baselines.hpp"
