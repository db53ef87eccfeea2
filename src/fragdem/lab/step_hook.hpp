// Something that acts on the run between steps (the in-run replacement breakage is one): the
// run driver calls every hook before and after each step, in the order they were registered.
#pragma once
#include "fragdem/engine/engine.hpp"

namespace fragdem::lab {

class StepHook {
 public:
  virtual ~StepHook() = default;
  // Before the step (e.g. to ask the engine for the contact forces of the coming step).
  virtual void before_step(engine::Engine& /*engine*/) {}
  // After the step (e.g. to replace the grains that broke in it).
  virtual void after_step(engine::Engine& /*engine*/) {}
};

}  // namespace fragdem::lab
