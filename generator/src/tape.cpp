// Sorting a Function's DAG into steps, with dead-slot reuse, and running them.
#include "rumex/gen/tape.hpp"

#include <algorithm>
#include <set>
#include <tuple>
#include <stdexcept>
#include <unordered_map>

namespace rumex::gen {
namespace {

struct InputLocation {
  std::size_t input;
  std::size_t element;
};

// Height of every non-leaf node reachable from the outputs (leaves count 0).
std::unordered_map<const Node*, int> heights(const Function& function) {
  std::unordered_map<const Node*, int> height;
  for (const FunctionOutput& out : function.outputs()) {
    for (Expr root : out.values) {
      if (root.node()->arity == 0 || height.count(root.node())) continue;
      std::vector<std::pair<const Node*, int>> stack{{root.node(), 0}};
      while (!stack.empty()) {
        auto& [node, next] = stack.back();
        if (next < node->arity) {
          const Node* child = node->args[next++];
          if (child->arity > 0 && !height.count(child)) stack.emplace_back(child, 0);
        } else {
          int h = 0;
          for (int a = 0; a < node->arity; ++a)
            if (node->args[a]->arity > 0) h = std::max(h, height.at(node->args[a]));
          height[node] = h + 1;
          stack.pop_back();
        }
      }
    }
  }
  return height;
}

// Post-order over all outputs, in output order. Among a node's arguments the
// taller one goes first (Sethi-Ullman): a long chain is then computed before
// the short operands that join it, instead of holding all of them in slots.
// Ties keep argument order, so the same Function always gives the same sequence.
std::vector<const Node*> compute_order(const Function& function) {
  const auto height = heights(function);
  auto child_order = [&](const Node* node) {
    std::array<int, 3> order{0, 1, 2};
    auto h = [&](int a) { return node->args[a]->arity > 0 ? height.at(node->args[a]) : 0; };
    std::stable_sort(order.begin(), order.begin() + node->arity, [&](int a, int b) { return h(a) > h(b); });
    return order;
  };
  std::vector<const Node*> order;
  std::unordered_map<const Node*, bool> seen;
  for (const FunctionOutput& out : function.outputs()) {
    for (Expr root : out.values) {
      if (root.node()->arity == 0 || seen[root.node()]) continue;
      std::vector<std::tuple<const Node*, int, std::array<int, 3>>> stack{{root.node(), 0, child_order(root.node())}};
      seen[root.node()] = true;
      while (!stack.empty()) {
        auto& [node, next, children] = stack.back();
        if (next < node->arity) {
          const Node* child = node->args[children[next++]];
          if (child->arity > 0 && !seen[child]) {
            seen[child] = true;
            stack.emplace_back(child, 0, child_order(child));
          }
        } else {
          order.push_back(node);
          stack.pop_back();
        }
      }
    }
  }
  return order;
}

}  // namespace

std::size_t Tape::compute_steps() const {
  std::size_t n = 0;
  for (const Step& s : steps) n += s.kind == Step::Kind::kCompute;
  return n;
}

Tape record_tape(const Function& function) {
  std::unordered_map<const Node*, InputLocation> inputs;
  for (std::size_t i = 0; i < function.inputs().size(); ++i) {
    const SymbolVector& in = function.inputs()[i];
    for (std::size_t e = 0; e < in.size(); ++e) inputs.emplace(in[e].node(), InputLocation{i, e});
  }

  Tape tape;
  tape.input_used.assign(function.inputs().size(), false);
  const std::vector<const Node*> order = compute_order(function);
  std::unordered_map<const Node*, std::size_t> slot_of;

  auto operand = [&](const Node* n) {
    Operand op;
    if (n->op == OpCode::kConstant) {
      op.kind = Operand::Kind::kConstant;
      op.value = n->param;
    } else if (n->op == OpCode::kSymbol) {
      auto it = inputs.find(n);
      if (it == inputs.end())
        throw std::invalid_argument("function " + function.name() + " uses symbol " + to_string(Expr(n)) +
                                    ", which is not among its inputs");
      op.kind = Operand::Kind::kInput;
      op.index = it->second.input;
      op.element = it->second.element;
      tape.input_used[op.index] = true;
    } else {
      op.kind = Operand::Kind::kSlot;
      op.index = slot_of.at(n);
    }
    return op;
  };

  auto store = [&](std::size_t output, std::size_t element, const Node* value) {
    Step step;
    step.kind = Step::Kind::kStore;
    step.output = output;
    step.element = element;
    step.args[0] = operand(value);
    tape.steps.push_back(step);
  };

  // Stores of each computed node go right after its computation, so a value
  // that is only an output dies at once and frees its slot.
  std::unordered_map<const Node*, std::vector<std::pair<std::size_t, std::size_t>>> stores_of;
  for (std::size_t k = 0; k < function.outputs().size(); ++k) {
    const auto& values = function.outputs()[k].values;
    tape.output_sizes.push_back(values.size());
    for (std::size_t e = 0; e < values.size(); ++e) {
      const Node* n = values[e].node();
      if (n->arity == 0) {
        store(k, e, n);
      } else {
        stores_of[n].emplace_back(k, e);
      }
    }
  }

  // Position of each node's last reader, counted in nodes of `order`.
  std::unordered_map<const Node*, std::size_t> last_use;
  for (std::size_t t = 0; t < order.size(); ++t) {
    last_use[order[t]] = t;  // its own stores, if any, come right after it
    for (int a = 0; a < order[t]->arity; ++a) last_use[order[t]->args[a]] = t;
  }

  std::set<std::size_t> free_slots;  // ordered: always reuse the lowest slot
  for (std::size_t t = 0; t < order.size(); ++t) {
    const Node* n = order[t];
    Step step;
    step.op = n->op;
    step.param = n->param;
    step.arity = n->arity;
    for (int a = 0; a < n->arity; ++a) step.args[a] = operand(n->args[a]);
    for (int a = 0; a < n->arity; ++a) {
      const Node* arg = n->args[a];
      if (arg->arity > 0 && last_use.at(arg) == t) free_slots.insert(slot_of.at(arg));
    }
    if (free_slots.empty()) {
      step.slot = tape.work_size++;
    } else {
      step.slot = *free_slots.begin();
      free_slots.erase(free_slots.begin());
    }
    slot_of[n] = step.slot;
    tape.uses_special_functions = tape.uses_special_functions || needs_special_functions(n->op);
    tape.steps.push_back(step);

    if (auto it = stores_of.find(n); it != stores_of.end())
      for (auto [k, e] : it->second) store(k, e, n);
    if (last_use.at(n) == t) free_slots.insert(step.slot);  // an output nobody reads
  }
  return tape;
}

void run_tape(const Tape& tape, const std::vector<const double*>& inputs,
              std::vector<std::vector<double>>& outputs, std::vector<double>& work) {
  work.assign(tape.work_size, 0.0);
  outputs.resize(tape.output_sizes.size());
  for (std::size_t k = 0; k < outputs.size(); ++k) outputs[k].assign(tape.output_sizes[k], 0.0);

  auto value = [&](const Operand& op) {
    switch (op.kind) {
      case Operand::Kind::kSlot: return work[op.index];
      case Operand::Kind::kInput: return inputs[op.index][op.element];
      case Operand::Kind::kConstant: return op.value;
    }
    return 0.0;
  };
  for (const Step& step : tape.steps) {
    if (step.kind == Step::Kind::kStore) {
      outputs[step.output][step.element] = value(step.args[0]);
      continue;
    }
    double args[3] = {0.0, 0.0, 0.0};
    for (std::size_t a = 0; a < step.arity; ++a) args[a] = value(step.args[a]);
    work[step.slot] = op_info(step.op).eval(args, step.param);
  }
}

}  // namespace rumex::gen
