// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Boost.Graph (Siek, Lee & Lumsdaine, The Boost Graph Library, 2002): its disjoint sets
// (Tarjan's union-find) for the components and breadth_first_visit for the periodic-image
// bookkeeping.
#include "analysis/GraphAdaptor.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/breadth_first_search.hpp>
#include <boost/pending/disjoint_sets.hpp>
#include <boost/pending/queue.hpp>

namespace beadpack {

namespace {
using Graph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                          boost::property<boost::edge_index_t, std::size_t>>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;
using Edge = boost::graph_traits<Graph>::edge_descriptor;

Graph make_graph(std::size_t nodes, std::span<const std::uint32_t> from,
                 std::span<const std::uint32_t> to) {
  Graph g(nodes);
  for (std::size_t k = 0; k < from.size(); ++k) boost::add_edge(from[k], to[k], k, g);
  return g;
}

// Unwraps each component along one axis: image[v] = image[u] + shift along the tree, and any
// other edge that disagrees marks the component as wrapping.
class ImageVisitor : public boost::default_bfs_visitor {
 public:
  ImageVisitor(std::span<const std::uint32_t> from, std::span<const std::int32_t> shift,
               std::vector<std::int64_t>& image, bool& wraps)
      : m_from(from), m_shift(shift), m_image(&image), m_wraps(&wraps) {}

  void tree_edge(Edge e, const Graph& g) const {
    (*m_image)[boost::target(e, g)] = (*m_image)[boost::source(e, g)] + step(e, g);
  }
  void non_tree_edge(Edge e, const Graph& g) const {
    if ((*m_image)[boost::target(e, g)] != (*m_image)[boost::source(e, g)] + step(e, g))
      *m_wraps = true;
  }

 private:
  std::int64_t step(Edge e, const Graph& g) const {
    const std::size_t k = boost::get(boost::edge_index, g, e);
    const std::int64_t s = m_shift[k];
    return boost::source(e, g) == m_from[k] ? s : -s;
  }
  std::span<const std::uint32_t> m_from;
  std::span<const std::int32_t> m_shift;
  std::vector<std::int64_t>* m_image;
  bool* m_wraps;
};
}  // namespace

ComponentLabels connected_components(std::size_t nodes, std::span<const std::uint32_t> from,
                                     std::span<const std::uint32_t> to) {
  // Boost's disjoint sets (union by rank, path compression): O(E α(N)) and no adjacency
  // structure, which at 10^6 particles is several times faster than building an
  // adjacency_list for boost::connected_components; the labels are the same partition.
  std::vector<std::size_t> rank(nodes, 0);
  std::vector<std::size_t> parent(nodes);
  boost::disjoint_sets<std::size_t*, std::size_t*> sets(rank.data(), parent.data());
  for (std::size_t v = 0; v < nodes; ++v) sets.make_set(v);
  for (std::size_t k = 0; k < from.size(); ++k) sets.union_set(from[k], to[k]);
  // Components numbered in order of their lowest node, so labels do not depend on the order
  // of the edges.
  ComponentLabels out;
  out.label.assign(nodes, 0);
  constexpr std::uint32_t unset = ~std::uint32_t{0};
  std::vector<std::uint32_t> label_of_root(nodes, unset);
  for (std::size_t v = 0; v < nodes; ++v) {
    const std::size_t root = sets.find_set(v);
    if (label_of_root[root] == unset) label_of_root[root] = static_cast<std::uint32_t>(out.count++);
    out.label[v] = label_of_root[root];
  }
  return out;
}

std::vector<std::uint8_t> wrapping_components(std::size_t nodes,
                                              std::span<const std::uint32_t> from,
                                              std::span<const std::uint32_t> to,
                                              std::span<const std::int32_t> shift,
                                              const ComponentLabels& components) {
  const Graph g = make_graph(nodes, from, to);
  std::vector<std::uint8_t> wraps(components.count, 0);
  std::vector<std::int64_t> image(nodes, 0);
  std::vector<boost::default_color_type> color(nodes, boost::white_color);
  auto color_map =
      boost::make_iterator_property_map(color.begin(), boost::get(boost::vertex_index, g));
  boost::queue<Vertex> queue;
  for (Vertex s = 0; s < nodes; ++s) {
    if (color[s] != boost::white_color) continue;
    bool wrapped = false;
    boost::breadth_first_visit(g, s, queue, ImageVisitor(from, shift, image, wrapped), color_map);
    if (wrapped) wraps[components.label[s]] = 1;
  }
  return wraps;
}

}  // namespace beadpack
