#include "line_chains.h"

#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

namespace adit::dxf {

namespace {

struct CellHash {
  std::size_t operator()(const std::array<long long, 3>& c) const {
    return static_cast<std::size_t>(c[0] * 73856093LL ^ c[1] * 19349663LL ^ c[2] * 83492791LL);
  }
};

// Endpoint clusters: points within `tolerance` of an earlier endpoint share
// its node id.
class EndpointNodes {
 public:
  explicit EndpointNodes(double tolerance) : tolerance_(tolerance), cell_(tolerance > 0 ? tolerance : 1.0) {}
  std::size_t node(Vec3 p) {
    const std::array<long long, 3> c = cell(p);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto it = grid_.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid_.end()) continue;
          for (std::size_t id : it->second) {
            Vec3 d = p - points_[id];
            if (norm(d) <= tolerance_) return id;
          }
        }
    points_.push_back(p);
    grid_[c].push_back(points_.size() - 1);
    return points_.size() - 1;
  }

 private:
  std::array<long long, 3> cell(Vec3 p) const {
    auto q = [&](double v) {
      double k = std::floor(v / cell_);
      return static_cast<long long>(std::max(-4e18, std::min(4e18, k)));
    };
    return {q(p.x), q(p.y), q(p.z)};
  }
  double tolerance_, cell_;
  std::vector<Vec3> points_;
  std::unordered_map<std::array<long long, 3>, std::vector<std::size_t>, CellHash> grid_;
};

std::vector<Polyline> join_layer(const std::vector<const Piece*>& pieces, double tolerance) {
  EndpointNodes nodes(tolerance);
  std::vector<std::array<std::size_t, 2>> ends(pieces.size());
  std::map<std::size_t, std::vector<std::size_t>> incident;  // node -> pieces (once per end)
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    ends[i] = {nodes.node(pieces[i]->points.front()), nodes.node(pieces[i]->points.back())};
    incident[ends[i][0]].push_back(i);
    incident[ends[i][1]].push_back(i);
  }
  std::vector<bool> used(pieces.size(), false);
  std::vector<Polyline> chains;
  auto walk = [&](std::size_t first, bool reversed) {
    Polyline chain;
    chain.layer = pieces[first]->layer;
    chain.name = pieces[first]->name;
    std::size_t piece = first, start_node = ends[first][reversed ? 1 : 0], node = start_node;
    bool flip = reversed;
    std::size_t count = 0;
    while (true) {
      used[piece] = true;
      ++count;
      const auto& pts = pieces[piece]->points;
      for (std::size_t k = 0; k < pts.size(); ++k) {
        if (k == 0 && !chain.points.empty()) continue;  // the joint, already there
        chain.points.push_back(flip ? pts[pts.size() - 1 - k] : pts[k]);
      }
      node = ends[piece][flip ? 0 : 1];
      const auto& around = incident[node];
      if (around.size() != 2 || node == start_node) break;
      const std::size_t next = around[0] == piece ? around[1] : around[0];
      if (used[next]) break;
      flip = ends[next][0] != node;
      piece = next;
    }
    if (count > 1) chain.name += " chain";
    if (node == start_node && chain.points.size() > 2) {
      chain.points.pop_back();
      chain.closed = true;
    }
    chains.push_back(std::move(chain));
  };
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (used[i]) continue;
    if (incident[ends[i][0]].size() != 2) walk(i, false);
    else if (incident[ends[i][1]].size() != 2) walk(i, true);
  }
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if (!used[i]) walk(i, false);  // what is left forms loops
  return chains;
}

}  // namespace

std::vector<Polyline> join_pieces(const std::vector<Piece>& pieces, double tolerance) {
  std::map<std::string, std::vector<const Piece*>> by_layer;
  std::vector<std::string> layer_order;
  for (const Piece& p : pieces) {
    if (p.points.size() < 2) continue;
    auto [it, inserted] = by_layer.try_emplace(p.layer);
    if (inserted) layer_order.push_back(p.layer);
    it->second.push_back(&p);
  }
  std::vector<Polyline> out;
  for (const std::string& layer : layer_order) {
    auto chains = join_layer(by_layer[layer], tolerance);
    out.insert(out.end(), std::make_move_iterator(chains.begin()), std::make_move_iterator(chains.end()));
  }
  return out;
}

}  // namespace adit::dxf
