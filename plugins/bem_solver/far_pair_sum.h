// The three passes both fast sums make over a far-pair plan (far_pairs.h),
// whatever they carry: fields at grid and probe points (fast_field.cpp) or
// the right-hand sides at the nodes (fast_loads.cpp).
//   1. the point sources of each element cluster that needs them, spread
//      onto the p^3 Chebyshev nodes of its box;
//   2. the values at the Chebyshev nodes of each target cluster that needs
//      them, from its Targets and Both pairs;
//   3. each target, leaf by leaf: its near pairs, then from the root down
//      the Direct and Sources pairs of every cluster containing it and the
//      values interpolated from those clusters' nodes.
// Every target sums in a fixed order, so the result does not depend on the
// thread count. A Payload provides:
//   Source: has Vec3 position and add_scaled(const Source&, double w)
//   Value:  what a target sums, with static add_scaled(Value&, const Value&, double w)
//   const Source& source(std::uint32_t element) const;   // its point source
//   void add_source(const Source&, Vec3 x, Value&) const;
//   void add_far(std::uint32_t element, Vec3 x, Value&) const;  // the one-point rule
//   // the near elements elements[0..count) of a target, in that order:
//   void add_near(const std::uint32_t* elements, std::size_t count, std::uint32_t target,
//                 Vec3 x, Value&) const;
#pragma once

#include "chebyshev_box.h"
#include "far_pairs.h"
#include "parallel.h"

#include <algorithm>
#include <vector>

namespace adit::bem {

struct FarPairStages {  // progress messages of the three passes
  const char* sources;
  const char* nodes;
  const char* targets;
};

// Values by target; targets[k] at positions[k]. p: Chebyshev points per axis.
template <class Payload>
std::vector<typename Payload::Value> sum_far_pairs(
    const Payload& payload, const ClusterTree& targets, const std::vector<Vec3>& positions,
    const ClusterTree& elements, const FarPairPlan& plan, int p, int threads, Progress& progress,
    const FarPairStages& stages) {
  using Source = typename Payload::Source;
  using Value = typename Payload::Value;
  const int n_nodes = p * p * p;

  std::vector<std::vector<Source>> cluster_sources(elements.clusters.size());
  std::vector<int> source_clusters;
  for (std::size_t c = 0; c < elements.clusters.size(); ++c)
    if (plan.needs_sources[c]) source_clusters.push_back(static_cast<int>(c));
  parallel_chunks(source_clusters.size(), threads, progress, stages.sources,
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    std::vector<double> w(n_nodes);
                    for (std::size_t k = begin; k < end && !counter.stop; ++k) {
                      const Cluster& c = elements.clusters[source_clusters[k]];
                      const ChebyshevBox box(c.box, p);
                      std::vector<Source>& out = cluster_sources[source_clusters[k]];
                      out.assign(n_nodes, Source{});
                      for (int m = 0; m < n_nodes; ++m) out[m].position = box.node(m);
                      for (std::uint32_t q = c.begin; q < c.end; ++q) {
                        const Source& s = payload.source(elements.order[q]);
                        box.weights(s.position, w.data());
                        for (int m = 0; m < n_nodes; ++m) out[m].add_scaled(s, w[m]);
                      }
                      ++counter.done;
                    }
                  });

  std::vector<std::vector<Value>> local(targets.clusters.size());
  std::vector<int> local_clusters;
  for (std::size_t c = 0; c < targets.clusters.size(); ++c)
    if (plan.has_local[c]) local_clusters.push_back(static_cast<int>(c));
  parallel_chunks(local_clusters.size(), threads, progress, stages.nodes,
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    for (std::size_t k = begin; k < end && !counter.stop; ++k) {
                      const int b = local_clusters[k];
                      const ChebyshevBox box(targets.clusters[b].box, p);
                      std::vector<Value>& out = local[b];
                      out.assign(n_nodes, Value{});
                      for (const FarPair& pair : plan.far_of[b]) {
                        const Cluster& c = elements.clusters[pair.cluster];
                        for (int m = 0; m < n_nodes; ++m) {
                          const Vec3 x = box.node(m);
                          if (pair.mode == FarMode::Targets) {
                            for (std::uint32_t q = c.begin; q < c.end; ++q)
                              payload.add_far(elements.order[q], x, out[m]);
                          } else if (pair.mode == FarMode::Both) {
                            for (const Source& s : cluster_sources[pair.cluster])
                              payload.add_source(s, x, out[m]);
                          }
                        }
                      }
                      ++counter.done;
                    }
                  });

  const std::vector<int> parent = parents_of(targets);
  std::vector<Value> sums(positions.size(), Value{});
  parallel_chunks(targets.leaves.size(), threads, progress, stages.targets,
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    std::vector<double> w(n_nodes);
                    std::vector<int> chain;
                    for (std::size_t k = begin; k < end && !counter.stop; ++k) {
                      const int leaf = targets.leaves[k];
                      chain.clear();
                      for (int c = leaf; c >= 0; c = parent[c]) chain.push_back(c);
                      std::reverse(chain.begin(), chain.end());
                      const Cluster& t = targets.clusters[leaf];
                      for (std::uint32_t pos = t.begin; pos < t.end; ++pos) {
                        const std::uint32_t target = targets.order[pos];
                        const Vec3 x = positions[target];
                        Value& out = sums[target];
                        for (int col : plan.near_of[leaf]) {
                          const Cluster& c = elements.clusters[col];
                          payload.add_near(elements.order.data() + c.begin, c.size(), target, x,
                                           out);
                        }
                        for (int b : chain) {
                          for (const FarPair& pair : plan.far_of[b]) {
                            const Cluster& c = elements.clusters[pair.cluster];
                            if (pair.mode == FarMode::Direct) {
                              for (std::uint32_t q = c.begin; q < c.end; ++q)
                                payload.add_far(elements.order[q], x, out);
                            } else if (pair.mode == FarMode::Sources) {
                              for (const Source& s : cluster_sources[pair.cluster])
                                payload.add_source(s, x, out);
                            }
                          }
                          if (plan.has_local[b]) {
                            const ChebyshevBox box(targets.clusters[b].box, p);
                            box.weights(x, w.data());
                            for (int m = 0; m < n_nodes; ++m)
                              Payload::add_scaled(out, local[b][m], w[m]);
                          }
                        }
                      }
                      ++counter.done;
                    }
                  });
  return sums;
}

}  // namespace adit::bem
