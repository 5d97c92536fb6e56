// A tape: a Function's DAG sorted once into a straight-line list of steps with
// work slots reused once their value is dead. The interpreter, the C emitter and
// the size report all walk this same tape.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "rumex/gen/function.hpp"
#include "rumex/gen/ops.hpp"

namespace rumex::gen {

struct Operand {
  enum class Kind { kSlot, kInput, kConstant };
  Kind kind = Kind::kConstant;
  std::size_t index = 0;    // kSlot: work slot; kInput: which input
  std::size_t element = 0;  // kInput: element of that input
  double value = 0.0;       // kConstant
};

struct Step {
  enum class Kind { kCompute, kStore };
  Kind kind = Kind::kCompute;
  // kCompute: w[slot] = op(args[0..arity)) with `param` as in Node::param.
  OpCode op{};
  double param = 0.0;
  std::size_t slot = 0;
  std::size_t arity = 0;
  std::array<Operand, 3> args{};
  // kStore: outputs[output][element] = args[0].
  std::size_t output = 0;
  std::size_t element = 0;
};

struct Tape {
  std::vector<Step> steps;
  std::size_t work_size = 0;               // doubles of scratch the steps need
  std::vector<bool> input_used;            // per input: read by any step
  std::vector<std::size_t> output_sizes;   // per output: number of stored values
  bool uses_special_functions = false;     // some step needs templates/special_functions.c
  std::size_t compute_steps() const;
};

// Throws std::invalid_argument if an output uses a symbol that is not an input.
Tape record_tape(const Function& function);

// Runs the tape. `inputs[i]` must hold the input's size; `outputs[k]` is
// resized to the output's length. `work` is resized to tape.work_size.
void run_tape(const Tape& tape, const std::vector<const double*>& inputs,
              std::vector<std::vector<double>>& outputs, std::vector<double>& work);

}  // namespace rumex::gen
