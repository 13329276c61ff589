#include "footnav/pipeline/step_stride_join.hpp"

namespace footnav::pipeline {

namespace {

/// The same swing: the stride's contacts [tc, ic] overlap the step's moving samples.
bool same_swing(const core::StepEvent& step, const core::GaitStride& stride) {
  return stride.tc_sample <= step.p_end_sample && stride.ic_sample >= step.first_sample;
}

}  // namespace

void StepStrideJoin::step(const core::StepEvent& s) {
  steps_.push_back(s);
  drain();
}

void StepStrideJoin::stride(const core::MeasuredStride& s) {
  strides_.push_back(s);
  drain();
}

void StepStrideJoin::drain() {
  while (!steps_.empty() && !strides_.empty()) {
    const core::StepEvent& step = steps_.front();
    const core::MeasuredStride& stride = strides_.front();
    if (same_swing(step, stride.events)) {
      emit_(step, &stride);
      steps_.pop_front();
      strides_.pop_front();
    } else if (stride.events.ic_sample < step.first_sample) {
      strides_.pop_front();  // a swing that was no step
    } else {
      emit_(step, nullptr);  // a step without a stride
      steps_.pop_front();
    }
  }
}

void StepStrideJoin::pose(uint64_t index) {
  while (!steps_.empty() && index > steps_.front().p_end_sample + kWaitSamples) {
    emit_(steps_.front(), nullptr);
    steps_.pop_front();
  }
  while (!strides_.empty() && index > strides_.front().events.final_sample + kWaitSamples) strides_.pop_front();
}

void StepStrideJoin::finish() {
  drain();
  for (const core::StepEvent& s : steps_) emit_(s, nullptr);
  steps_.clear();
  strides_.clear();
}

}  // namespace footnav::pipeline
