// The node pool: hash-consing, simplification at construction, structural hashing.
#include "rumex/gen/expr.hpp"

#include <algorithm>
#include <bit>
#include <deque>
#include <functional>
#include <stdexcept>
#include <unordered_map>

#include "rumex/gen/ops.hpp"

namespace rumex::gen {
namespace {

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  // A splitmix-style combiner: good avalanche, fully deterministic.
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ULL;
  return h ^ (h >> 29);
}

std::uint64_t string_hash(std::string_view s) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

struct NodeKey {
  OpCode op;
  std::uint64_t param_bits;
  std::array<const Node*, 3> args;
  std::uint32_t symbol_group;
  std::uint32_t symbol_index;
  bool operator==(const NodeKey&) const = default;
};

struct NodeKeyHash {
  std::size_t operator()(const NodeKey& k) const {
    std::uint64_t h = mix(static_cast<std::uint64_t>(k.op), k.param_bits);
    for (const Node* a : k.args) h = mix(h, std::bit_cast<std::uintptr_t>(a));
    h = mix(h, (std::uint64_t{k.symbol_group} << 32) | k.symbol_index);
    return static_cast<std::size_t>(h);
  }
};

class Pool {
 public:
  static Pool& instance() {
    static Pool pool;
    return pool;
  }

  const Node* intern(OpCode op, double param, std::span<const Expr> args, std::uint32_t group,
                     std::uint32_t index) {
    NodeKey key{op, std::bit_cast<std::uint64_t>(param), {nullptr, nullptr, nullptr}, group, index};
    for (std::size_t i = 0; i < args.size(); ++i) key.args[i] = args[i].node();
    if (auto it = table_.find(key); it != table_.end()) return it->second;

    std::uint64_t h = mix(static_cast<std::uint64_t>(op) + 1, key.param_bits);
    for (std::size_t i = 0; i < args.size(); ++i) h = mix(h, args[i].node()->hash);
    if (op == OpCode::kSymbol) h = mix(mix(h, string_hash(group_names_[group])), index);

    Node& node = nodes_.emplace_back(Node{op, static_cast<std::uint8_t>(args.size()), param,
                                          key.args, group, index, h});
    table_.emplace(key, &node);
    return &node;
  }

  std::uint32_t group_id(std::string_view name) {
    for (std::uint32_t i = 0; i < group_names_.size(); ++i)
      if (group_names_[i] == name) return i;
    group_names_.emplace_back(name);
    return static_cast<std::uint32_t>(group_names_.size() - 1);
  }

  const std::string& group_name(std::uint32_t id) const { return group_names_.at(id); }
  std::size_t size() const { return nodes_.size(); }

 private:
  std::deque<Node> nodes_;  // deque: node addresses stay valid as the pool grows
  std::unordered_map<NodeKey, const Node*, NodeKeyHash> table_;
  std::vector<std::string> group_names_;
};

// A total order on expressions that depends only on their content, so the
// canonical operand order (and with it the emitted C) never depends on which
// expression happened to be built first.
bool structural_less(const Node* a, const Node* b) {
  if (a == b) return false;
  // Constants go last, so the C reads "x * 2.0" and "w[0] + 1.0" throughout.
  const bool a_constant = a->op == OpCode::kConstant, b_constant = b->op == OpCode::kConstant;
  if (a_constant != b_constant) return b_constant;
  if (a->hash != b->hash) return a->hash < b->hash;
  if (a->op != b->op) return a->op < b->op;
  if (a->param != b->param) return a->param < b->param;
  if (a->op == OpCode::kSymbol) {
    const auto& pool = Pool::instance();
    if (a->symbol_group != b->symbol_group)
      return pool.group_name(a->symbol_group) < pool.group_name(b->symbol_group);
    return a->symbol_index < b->symbol_index;
  }
  for (int i = 0; i < a->arity; ++i) {
    if (a->args[i] != b->args[i]) return structural_less(a->args[i], b->args[i]);
  }
  return false;
}

const Node* constant_node(double value) {
  if (value == 0.0) value = 0.0;  // one zero: -0.0 and 0.0 share a node
  return Pool::instance().intern(OpCode::kConstant, value, {}, 0, 0);
}

}  // namespace

Expr::Expr() : node_(constant_node(0.0)) {}
Expr::Expr(double value) : node_(constant_node(value)) {}

OpCode Expr::op() const { return node_->op; }
bool Expr::is_constant() const { return node_->op == OpCode::kConstant; }
bool Expr::is_constant(double value) const { return is_constant() && node_->param == value; }
bool Expr::is_symbol() const { return node_->op == OpCode::kSymbol; }
double Expr::constant_value() const { return node_->param; }

Expr make_expr(OpCode op, std::vector<Expr> args, double param) {
  const OpInfo& info = op_info(op);
  if (static_cast<int>(args.size()) != info.arity)
    throw std::invalid_argument("operation " + std::string(info.name) + " takes " +
                                std::to_string(info.arity) + " arguments");

  bool all_constant = !args.empty();
  std::array<double, 3> values{};
  for (std::size_t i = 0; i < args.size(); ++i) {
    all_constant = all_constant && args[i].is_constant();
    if (args[i].is_constant()) values[i] = args[i].constant_value();
  }
  if (all_constant) return Expr(info.eval(values.data(), param));

  if (info.simplify != nullptr) {
    Expr simpler = info.simplify(args, param);
    if (simpler.node() != nullptr) return simpler;
  }
  if (info.commutative && structural_less(args[1].node(), args[0].node())) std::swap(args[0], args[1]);
  return Expr(Pool::instance().intern(op, param, args, 0, 0));
}

SymbolVector::SymbolVector(std::string_view name, std::size_t size) : name_(name) {
  if (name.empty()) throw std::invalid_argument("a symbol vector needs a name");
  Pool& pool = Pool::instance();
  const std::uint32_t group = pool.group_id(name);
  elements_.reserve(size);
  for (std::size_t i = 0; i < size; ++i)
    elements_.emplace_back(pool.intern(OpCode::kSymbol, 0.0, {}, group, static_cast<std::uint32_t>(i)));
}

const std::string& symbol_group_name(Expr symbol) {
  if (!symbol.is_symbol()) throw std::invalid_argument("not a symbol: " + to_string(symbol));
  return Pool::instance().group_name(symbol.node()->symbol_group);
}

std::size_t symbol_element(Expr symbol) {
  if (!symbol.is_symbol()) throw std::invalid_argument("not a symbol: " + to_string(symbol));
  return symbol.node()->symbol_index;
}

std::size_t expression_pool_size() { return Pool::instance().size(); }

std::size_t tree_size(Expr e) {
  std::unordered_map<const Node*, std::size_t> memo;
  std::function<std::size_t(const Node*)> count = [&](const Node* n) -> std::size_t {
    if (n->arity == 0) return 0;
    if (auto it = memo.find(n); it != memo.end()) return it->second;
    std::size_t total = 1;
    for (int i = 0; i < n->arity; ++i) total += count(n->args[i]);
    memo.emplace(n, total);
    return total;
  };
  return count(e.node());
}

}  // namespace rumex::gen
