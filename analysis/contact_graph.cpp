// Contact graph: validation, the O(N^2) reference and the graph of a given contact list.
// The cell-list search is in cell_list_search.cpp.
#include "analysis/contact_graph.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "analysis/contact_graph_detail.hpp"

namespace thicken::analysis {

void validate_snapshot(const Snapshot& s) {
  const std::size_t n = s.x.size();
  if (s.y.size() != n || s.z.size() != n) throw std::invalid_argument("snapshot: x, y and z have different lengths");
  if (!s.radius.empty() && s.radius.size() != n)
    throw std::invalid_argument("snapshot: radius has " + std::to_string(s.radius.size()) + " entries for " +
                                std::to_string(n) + " particles");
  for (int a = 0; a < 3; ++a)
    if (!(s.L[a] > 0.0) || !std::isfinite(s.L[a]))
      throw std::invalid_argument("snapshot: box edge L[" + std::to_string(a) + "] must be > 0");
  if (!std::isfinite(s.le_offset)) throw std::invalid_argument("snapshot: Lees-Edwards offset is not finite");
  if (n > static_cast<std::size_t>(INT32_MAX)) throw std::invalid_argument("snapshot: too many particles");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.z[i]))
      throw std::invalid_argument("snapshot: position of particle " + std::to_string(i) + " is not finite");
  for (std::size_t i = 0; i < s.radius.size(); ++i)
    if (!(s.radius[i] >= 0.0) || !std::isfinite(s.radius[i]))
      throw std::invalid_argument("snapshot: radius of particle " + std::to_string(i) + " must be finite and >= 0");
  for (const Contact& c : s.contacts)
    if (c.i < 0 || c.j < 0 || static_cast<std::size_t>(c.i) >= n || static_cast<std::size_t>(c.j) >= n || c.i == c.j)
      throw std::invalid_argument("snapshot: contact (" + std::to_string(c.i) + ", " + std::to_string(c.j) +
                                  ") is not a pair of distinct particles");
}

namespace detail {

void prepare(const Snapshot& s, ContactGraph& g) {
  validate_snapshot(s);
  const std::size_t n = s.size();
  g.box = box_of(s);
  g.x.assign(s.x.begin(), s.x.end());
  g.y.assign(s.y.begin(), s.y.end());
  g.z.assign(s.z.begin(), s.z.end());
  for (std::size_t i = 0; i < n; ++i) g.box.wrap_position(g.x[i], g.y[i], g.z[i]);
  g.offset.assign(n + 1, 0);
  g.neighbour.clear();
  g.shift.clear();
}

void search_all_pairs(const Snapshot& s, ContactGraph& g) {
  const std::size_t n = s.size();
  const bool has_r = !s.radius.empty();
  for (std::size_t i = 0; i < n; ++i) {
    const double ai = has_r ? s.radius[i] : 0.5;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      double dx = g.x[j] - g.x[i], dy = g.y[j] - g.y[i], dz = g.z[j] - g.z[i];
      Shift sh;
      min_image(dx, dy, dz, g.box, sh);
      const double reach = ai + (has_r ? s.radius[j] : 0.5);
      if (dx * dx + dy * dy + dz * dz < reach * reach) {
        g.neighbour.push_back(static_cast<std::int32_t>(j));
        g.shift.push_back(sh);
      }
    }
    g.offset[i + 1] = static_cast<std::int64_t>(g.neighbour.size());
  }
}

}  // namespace detail

namespace {

// CSR from snapshot.contacts: counting sort by row, then merge repeated pairs within each row.
void graph_from_contacts(const Snapshot& s, ContactGraph& g) {
  const std::size_t n = s.size();
  std::vector<std::int64_t>& off = g.offset;
  for (const Contact& c : s.contacts) {
    ++off[c.i + 1];
    ++off[c.j + 1];
  }
  for (std::size_t i = 0; i < n; ++i) off[i + 1] += off[i];
  g.neighbour.resize(off[n]);
  g.shift.resize(off[n]);
  std::vector<std::int64_t> fill(off.begin(), off.end() - 1);
  for (const Contact& c : s.contacts) {
    double dx = g.x[c.j] - g.x[c.i], dy = g.y[c.j] - g.y[c.i], dz = g.z[c.j] - g.z[c.i];
    Shift sh;
    min_image(dx, dy, dz, g.box, sh);
    g.neighbour[fill[c.i]] = c.j;
    g.shift[fill[c.i]++] = sh;
    g.neighbour[fill[c.j]] = c.i;
    g.shift[fill[c.j]++] = -sh;
  }
  // Merge duplicates (a list holding both (i,j) and (j,i), as some LAMMPS outputs do): a stamp per
  // neighbour marks who was seen in the current row, so rows keep their order and cost O(degree).
  std::vector<std::int64_t> seen(n, -1);
  std::int64_t w = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t b = off[i], e = off[i + 1];
    off[i] = w;
    for (std::int64_t k = b; k < e; ++k) {
      const std::int32_t j = g.neighbour[k];
      if (seen[j] == static_cast<std::int64_t>(i)) continue;
      seen[j] = static_cast<std::int64_t>(i);
      g.neighbour[w] = j;
      g.shift[w++] = g.shift[k];
    }
  }
  off[n] = w;
  g.neighbour.resize(w);
  g.shift.resize(w);
}

}  // namespace

void build_contact_graph(const Snapshot& s, ContactGraph& g, CellListWorkspace& work) {
  detail::prepare(s, g);
  if (!s.contacts.empty())
    graph_from_contacts(s, g);
  else
    detail::search_cells(s, g, work);
}

ContactGraph build_contact_graph(const Snapshot& s) {
  ContactGraph g;
  CellListWorkspace w;
  build_contact_graph(s, g, w);
  return g;
}

ContactGraph build_contact_graph_reference(const Snapshot& s) {
  ContactGraph g;
  detail::prepare(s, g);
  detail::search_all_pairs(s, g);
  return g;
}

}  // namespace thicken::analysis
