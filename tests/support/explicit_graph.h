#pragma once
// Small explicit graphs for engine tests (no grid, no robot).

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "mrmha/engine/graph.h"
#include "mrmha/engine/heuristic.h"

namespace mrmha::test {

/// An adjacency-list graph with optional per-state representations.
class ExplicitGraph : public Graph {
 public:
  explicit ExplicitGraph(std::size_t n, std::size_t reps = 1) : adj_(n), rep_(n, 0), reps_(reps) {}
  void add_edge(std::uint32_t a, std::uint32_t b, double c) { adj_[a].push_back(Edge{StateId{b}, c}); }
  void add_undirected(std::uint32_t a, std::uint32_t b, double c) {
    add_edge(a, b, c);
    add_edge(b, a, c);
  }
  void set_rep(std::uint32_t s, RepresentationId r) { rep_[s] = r; }

  void successors(StateId s, GraphContext& /*ctx*/, std::vector<Edge>& out) const override {
    const auto& v = adj_[s.value()];
    out.insert(out.end(), v.begin(), v.end());
  }
  [[nodiscard]] std::size_t state_capacity() const override { return adj_.size(); }
  [[nodiscard]] bool is_valid_state(StateId s) const override { return s.value() < adj_.size(); }
  [[nodiscard]] double min_edge_cost() const override { return 1e-3; }
  [[nodiscard]] RepresentationId representation_of(StateId s) const override { return rep_[s.value()]; }
  [[nodiscard]] std::size_t representation_count() const override { return reps_; }

 private:
  std::vector<std::vector<Edge>> adj_;
  std::vector<RepresentationId> rep_;
  std::size_t reps_;
};

/// A heuristic from a table of values, with the flags the test claims.
class TableHeuristic final : public Heuristic {
 public:
  TableHeuristic(std::vector<double> v, bool admissible, bool consistent, std::string name = "table")
      : v_(std::move(v)), admissible_(admissible), consistent_(consistent), name_(std::move(name)) {}
  [[nodiscard]] double evaluate(StateId s) const override { return v_[s.value()]; }
  [[nodiscard]] bool admissible() const override { return admissible_; }
  [[nodiscard]] bool consistent() const override { return consistent_; }
  [[nodiscard]] std::string name() const override { return name_; }

 private:
  std::vector<double> v_;
  bool admissible_;
  bool consistent_;
  std::string name_;
};

/// An open W x H 4-connected lattice with unit costs; state id = y * W + x.
/// A hook runs on every successors() call (tests use it to synchronise).
class LatticeGraph final : public Graph {
 public:
  LatticeGraph(std::uint32_t w, std::uint32_t h) : w_(w), h_(h) {}
  std::function<void(StateId)> on_expand;

  void successors(StateId s, GraphContext& /*ctx*/, std::vector<Edge>& out) const override {
    if (on_expand) on_expand(s);
    const std::uint32_t x = s.value() % w_;
    const std::uint32_t y = s.value() / w_;
    if (x > 0) out.push_back(Edge{StateId{s.value() - 1}, 1.0});
    if (x + 1 < w_) out.push_back(Edge{StateId{s.value() + 1}, 1.0});
    if (y > 0) out.push_back(Edge{StateId{s.value() - w_}, 1.0});
    if (y + 1 < h_) out.push_back(Edge{StateId{s.value() + w_}, 1.0});
  }
  [[nodiscard]] std::size_t state_capacity() const override { return std::size_t{w_} * h_; }
  [[nodiscard]] bool is_valid_state(StateId s) const override { return s.value() < state_capacity(); }
  [[nodiscard]] double min_edge_cost() const override { return 1.0; }
  [[nodiscard]] StateId at(std::uint32_t x, std::uint32_t y) const { return StateId{y * w_ + x}; }

 private:
  std::uint32_t w_;
  std::uint32_t h_;
};

/// A W x H 4-connected lattice with random blocked cells and random entry
/// costs in [1, 3] (seeded), for bound tests: Manhattan distance is
/// consistent on it. Optionally throws from successors() at one state.
class RandomLattice final : public Graph {
 public:
  RandomLattice(std::uint32_t w, std::uint32_t h, double blocked, std::uint64_t seed) : w_(w), h_(h) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    free_.resize(std::size_t{w} * h);
    cost_.resize(free_.size());
    for (std::size_t i = 0; i < free_.size(); ++i) {
      free_[i] = u(rng) >= blocked ? 1 : 0;
      cost_[i] = 1.0 + 2.0 * u(rng);
    }
  }
  StateId throw_at;  // successors() of this state throws std::runtime_error

  void successors(StateId s, GraphContext& /*ctx*/, std::vector<Edge>& out) const override {
    if (s == throw_at) throw std::runtime_error("successor generator failed at " + describe(s));
    const std::uint32_t x = s.value() % w_;
    const std::uint32_t y = s.value() / w_;
    auto add = [&](std::uint32_t id) {
      if (free_[id] != 0) out.push_back(Edge{StateId{id}, cost_[id]});
    };
    if (x > 0) add(s.value() - 1);
    if (x + 1 < w_) add(s.value() + 1);
    if (y > 0) add(s.value() - w_);
    if (y + 1 < h_) add(s.value() + w_);
  }
  [[nodiscard]] std::size_t state_capacity() const override { return free_.size(); }
  [[nodiscard]] bool is_valid_state(StateId s) const override {
    return s.value() < free_.size() && free_[s.value()] != 0;
  }
  [[nodiscard]] double min_edge_cost() const override { return 1.0; }
  [[nodiscard]] std::string describe(StateId s) const override {
    return "(" + std::to_string(s.value() % w_) + ", " + std::to_string(s.value() / w_) + ")";
  }
  [[nodiscard]] std::uint32_t width() const { return w_; }
  [[nodiscard]] std::uint32_t height() const { return h_; }
  /// A random free cell.
  [[nodiscard]] StateId random_free(std::mt19937_64& rng) const {
    std::uniform_int_distribution<std::uint32_t> d(0, static_cast<std::uint32_t>(free_.size() - 1));
    while (true) {
      const std::uint32_t id = d(rng);
      if (free_[id] != 0) return StateId{id};
    }
  }

 private:
  std::uint32_t w_;
  std::uint32_t h_;
  std::vector<std::uint8_t> free_;
  std::vector<double> cost_;
};

/// Manhattan distance to a goal cell of a lattice of width w: consistent when
/// every edge costs >= 1. `scale` > 1 makes it inadmissible.
class ManhattanTo final : public Heuristic {
 public:
  ManhattanTo(std::uint32_t w, StateId goal, double scale = 1.0, std::string name = "manhattan")
      : w_(w), gx_(goal.value() % w), gy_(goal.value() / w), scale_(scale), name_(std::move(name)) {}
  [[nodiscard]] double evaluate(StateId s) const override {
    const auto x = static_cast<std::int64_t>(s.value() % w_);
    const auto y = static_cast<std::int64_t>(s.value() / w_);
    return scale_ * static_cast<double>(std::abs(x - gx_) + std::abs(y - gy_));
  }
  [[nodiscard]] bool admissible() const override { return scale_ <= 1.0; }
  [[nodiscard]] bool consistent() const override { return scale_ <= 1.0; }
  [[nodiscard]] std::string name() const override { return name_; }

 private:
  std::uint32_t w_;
  std::int64_t gx_;
  std::int64_t gy_;
  double scale_;
  std::string name_;
};

}  // namespace mrmha::test
