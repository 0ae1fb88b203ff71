#include "rose/eval/predictor.h"

namespace rose::eval {

const data::TrainingExposure& Predictor::training_exposure() const {
  static const data::TrainingExposure nothing_known;
  return nothing_known;
}

}  // namespace rose::eval
