#include "mrpb/reference_path.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <queue>
#include <utility>
#include <vector>

namespace mrpb {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;
// Tangent segments touch their circles at exactly r; rounding must not count as a cut.
constexpr double kSlack = 1e-7;             // m
constexpr double kArcStep = kPi / 2 / 157;  // rad between the points an arc is checked and drawn at
// Rounding allowance when distance bounds decide a cell instead of the exact query.
constexpr double kBoundSlack = 1e-9;  // m

Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
double norm(Vec2 a) { return std::hypot(a.x, a.y); }

// ---- step 1: the route over cells ---------------------------------------------------------

struct Cell {
  int x, y;
};

// The cells of the map and a ring of blocked ones around it, so a neighbour's index needs no
// bounds check; indices keep the map's row-major order.
class CellSpace {
 public:
  CellSpace(const SurfaceDistance& s, const DistanceField* centres, double clearance)
      : s_(s),
        centres_(centres),
        clearance_(clearance),
        stride_(s.width() + 2),
        state_(static_cast<std::size_t>(stride_) * (s.height() + 2), -1) {
    const std::size_t last_row = state_.size() - static_cast<std::size_t>(stride_);
    for (std::size_t x = 0; x < static_cast<std::size_t>(stride_); ++x)
      state_[x] = state_[last_row + x] = 0;
    for (std::size_t row = 0; row < state_.size(); row += static_cast<std::size_t>(stride_))
      state_[row] = state_[row + static_cast<std::size_t>(stride_) - 1] = 0;
  }

  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < s_.width() && y < s_.height(); }
  int stride() const { return stride_; }
  int index(int x, int y) const { return (y + 1) * stride_ + x + 1; }
  Cell cellAt(int i) const { return {i % stride_ - 1, i / stride_ - 1}; }
  std::size_t cells() const { return state_.size(); }
  bool lookedAt(int i) const { return state_[static_cast<std::size_t>(i)] >= 0; }
  bool freeAt(int i) {
    std::int8_t& st = state_[static_cast<std::size_t>(i)];
    if (st < 0) {
      const Cell c = cellAt(i);
      st = clearOf(c.x, c.y) ? 1 : 0;
    }
    return st == 1;
  }
  bool free(int x, int y) { return inside(x, y) && freeAt(index(x, y)); }
  void force(int x, int y) { state_[static_cast<std::size_t>(index(x, y))] = 1; }
  // Every cell the segment between two cell centres touches is free (Amanatides-Woo).
  bool lineFree(int x0, int y0, int x1, int y1) {
    const int sx = x1 > x0 ? 1 : -1, sy = y1 > y0 ? 1 : -1;
    const double dx = std::abs(x1 - x0), dy = std::abs(y1 - y0);
    double tx = dx > 0 ? 0.5 / dx : 2.0, ty = dy > 0 ? 0.5 / dy : 2.0;
    const double step_x = dx > 0 ? 1.0 / dx : 2.0, step_y = dy > 0 ? 1.0 / dy : 2.0;
    int x = x0, y = y0;
    while (true) {
      if (!free(x, y)) return false;
      if (x == x1 && y == y1) return true;
      if (std::abs(tx - ty) < 1e-12) {  // through a vertex: both side cells count
        if (!free(x + sx, y) || !free(x, y + sy)) return false;
        x += sx, y += sy, tx += step_x, ty += step_y;
      } else if (tx < ty) {
        x += sx, tx += step_x;
      } else {
        y += sy, ty += step_y;
      }
    }
  }

 private:
  // Whether the cell's centre keeps the clearance from the surface. The nearest obstacle centre,
  // at D, bounds the surface distance to [D - half diagonal, D - half side], which settles most
  // cells without the exact query.
  bool clearOf(int x, int y) const {
    if (centres_ != nullptr) {
      const double d = centres_->cellDistance(x, y), res = s_.resolution();
      if (d - res * (std::numbers::sqrt2 / 2.0) > clearance_ + kBoundSlack) return true;
      if (d - res / 2.0 < clearance_ - kBoundSlack) return false;
    }
    return s_.distance(s_.cellCentre(x, y)) >= clearance_;
  }

  const SurfaceDistance& s_;
  const DistanceField* centres_;
  double clearance_;
  int stride_;
  std::vector<std::int8_t> state_;  // -1 not looked at, 0 blocked, 1 free
};

// The A*'s open list, popping by (f, cell index) as std::priority_queue of the pairs does (as
// (f, y, x): the index is row-major, and a cell comes back without a division). The
// octile heuristic is consistent, so pops come in rising f (up to rounding): an entry waits
// unsorted in its bucket of f until the search gets there, and only the current bucket's are in
// a heap, so a pop walks a small heap. Buckets are a monotone function of f, so a later
// bucket's entries are all larger, and an entry for the current bucket or an earlier one (a
// rounding error below) joins the heap. The heap is 4-ary on keys that are one 128-bit integer,
// f's bits above y's and x's (f >= 0, so its bits order like it): a comparison is a carry, not two
// data-dependent branches, and the smallest child is chosen with selects. No two entries share a
// key (a cell is pushed again only with a smaller g, so with another f), so the pops do not
// depend on the order in which entries reach the heap.
class OpenList {
 public:
  explicit OpenList(double f0) : f0_(f0) { heap_.reserve(1024); }
  bool empty() const { return heap_.empty(); }
  void push(double f, Cell c) {
    const Key key = (static_cast<Key>(std::bit_cast<std::uint64_t>(f)) << 64) |
                    (static_cast<Key>(static_cast<std::uint32_t>(c.y)) << 32) |
                    static_cast<std::uint32_t>(c.x);
    const std::size_t b = bucketOf(f);
    if (b <= current_) return heapPush(key);
    if (b >= heads_.size()) heads_.resize(b + 1, kNone);
    std::uint32_t slot = free_;
    if (slot != kNone) {
      free_ = next_[slot];
    } else {
      slot = static_cast<std::uint32_t>(keys_.size());
      keys_.emplace_back();
      next_.emplace_back();
    }
    keys_[slot] = key;
    next_[slot] = heads_[b];
    heads_[b] = slot;
  }
  // `stale(f, c)` says whether the search would skip the entry when popped; a bucket's entries
  // it says so of as the bucket comes up (g only falls, so they stay stale) never enter the heap.
  template <class Stale>
  std::pair<double, Cell> pop(const Stale& stale) {
    const Key top = heap_.front(), last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) siftDown(0, last);
    while (heap_.empty() && current_ + 1 < heads_.size()) nextBucket(stale);
    return {fOf(top), cellOf(top)};
  }

 private:
  __extension__ using Key = unsigned __int128;
  static constexpr double kBucketsPerUnit = 32.0;  // of f, which counts in cell sides
  // Larger f shares the last bucket (still monotone in f): however long the route, there are at
  // most 64k buckets.
  static constexpr double kLastBucket = 65536;

  static double fOf(Key key) {
    return std::bit_cast<double>(static_cast<std::uint64_t>(key >> 64));
  }
  static Cell cellOf(Key key) {
    return {static_cast<int>(static_cast<std::uint32_t>(key)),
            static_cast<int>(static_cast<std::uint32_t>(key >> 32))};
  }
  std::size_t bucketOf(double f) const {
    const double b = std::clamp((f - f0_) * kBucketsPerUnit, 0.0, kLastBucket);
    return static_cast<std::size_t>(b);
  }
  // Moves the next bucket's live entries into the (empty) heap; their slots are reused.
  template <class Stale>
  void nextBucket(const Stale& stale) {
    for (std::uint32_t slot = heads_[++current_]; slot != kNone;) {
      const Key key = keys_[slot];
      if (!stale(fOf(key), cellOf(key))) heap_.push_back(key);
      const std::uint32_t next = next_[slot];
      next_[slot] = free_;
      free_ = slot;
      slot = next;
    }
    for (std::size_t k = (heap_.size() + 2) / 4; k-- > 0;) siftDown(k, heap_[k]);
  }
  void heapPush(Key key) {
    std::size_t hole = heap_.size();
    heap_.push_back(key);
    while (hole > 0 && key < heap_[(hole - 1) / 4]) {
      heap_[hole] = heap_[(hole - 1) / 4];
      hole = (hole - 1) / 4;
    }
    heap_[hole] = key;
  }
  // Places `key` at `hole` or below it, moving smaller children up.
  void siftDown(std::size_t hole, Key key) {
    const std::size_t n = heap_.size();
    while (true) {
      const std::size_t c = 4 * hole + 1;
      if (c >= n) break;
      const std::size_t m = c + 3 < n ? smallestOfFour(c) : smallestOf(c, n);
      if (!(heap_[m] < key)) break;
      heap_[hole] = heap_[m];
      hole = m;
    }
    heap_[hole] = key;
  }
  std::size_t smallestOfFour(std::size_t c) const {
    const std::size_t a = c + (heap_[c + 1] < heap_[c] ? 1 : 0);
    const std::size_t b = c + 2 + (heap_[c + 3] < heap_[c + 2] ? 1 : 0);
    return heap_[b] < heap_[a] ? b : a;
  }
  std::size_t smallestOf(std::size_t c, std::size_t n) const {
    std::size_t m = c;
    for (std::size_t k = c + 1; k < n; ++k) m = heap_[k] < heap_[m] ? k : m;
    return m;
  }

  static constexpr std::uint32_t kNone = ~std::uint32_t{0};

  double f0_;
  std::vector<Key> heap_;  // the current bucket's entries and earlier ones'
  // The later ones', unsorted: each bucket a list through slots of keys_ and next_, in one pool
  // (a pushed entry costs no allocation), with the slots of the buckets passed free for reuse.
  std::vector<std::uint32_t> heads_;
  std::vector<Key> keys_;
  std::vector<std::uint32_t> next_;
  std::uint32_t free_ = kNone;
  std::size_t current_ = 0;
};

// A* (octile, no corner cutting) from the start's cell to the goal's; empty when none.
std::vector<Cell> cellRoute(CellSpace& space, Cell from, Cell to) {
  const int w = space.stride();
  const auto octile = [&](Cell a) {
    const double dx = std::abs(a.x - to.x), dy = std::abs(a.y - to.y);
    return std::max(dx, dy) + (std::numbers::sqrt2 - 1.0) * std::min(dx, dy);
  };
  // A cell's g is set to infinity when its state is first looked at (the start's and the goal's,
  // which are forced free, here), and only free cells' are read: g and step need no filling,
  // and on a large map many of their pages are never touched. A cell's parent is kept as the
  // step to it, one byte (dx + 1 + 3 (dy + 1)): fewer pages for the kernel to zero.
  const std::unique_ptr<double[]> g(new double[space.cells()]);
  const std::unique_ptr<std::uint8_t[]> step(new std::uint8_t[space.cells()]);
  const auto free = [&](int n) {
    if (!space.lookedAt(n)) g[static_cast<std::size_t>(n)] = kInfinity;
    return space.freeAt(n);
  };
  OpenList open(octile(from));
  const int start = space.index(from.x, from.y), goal = space.index(to.x, to.y);
  g[static_cast<std::size_t>(goal)] = kInfinity;
  g[static_cast<std::size_t>(start)] = 0.0;
  open.push(octile(from), from);
  const auto stale = [&](double f, Cell c) {
    return f - octile(c) > g[static_cast<std::size_t>(space.index(c.x, c.y))] + 1e-9;
  };
  while (!open.empty()) {
    const auto [f, c] = open.pop(stale);
    if (stale(f, c)) continue;
    const int i = space.index(c.x, c.y);
    const double gi = g[static_cast<std::size_t>(i)];
    if (i == goal) break;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int n = i + dy * w + dx;
        if ((dx == 0 && dy == 0) || !free(n)) continue;
        if (dx != 0 && dy != 0 && (!free(i + dx) || !free(i + dy * w))) continue;
        const double cost = gi + (dx != 0 && dy != 0 ? std::numbers::sqrt2 : 1.0);
        if (cost < g[static_cast<std::size_t>(n)]) {
          g[static_cast<std::size_t>(n)] = cost;
          step[static_cast<std::size_t>(n)] = static_cast<std::uint8_t>(dx + 1 + 3 * (dy + 1));
          open.push(cost + octile({c.x + dx, c.y + dy}), {c.x + dx, c.y + dy});
        }
      }
    }
  }
  if (g[static_cast<std::size_t>(goal)] == kInfinity) return {};
  std::vector<Cell> route;
  const auto parent = [&](int n) {
    const int k = step[static_cast<std::size_t>(n)];
    return n - ((k / 3 - 1) * w + (k % 3 - 1));
  };
  for (int i = goal; i >= 0; i = i == start ? -1 : parent(i)) route.push_back(space.cellAt(i));
  std::reverse(route.begin(), route.end());
  return route;
}

// The route with every vertex dropped that a free straight line can skip (greedy, from the start).
std::vector<Cell> pulledRoute(CellSpace& space, const std::vector<Cell>& route) {
  std::vector<Cell> out{route.front()};
  for (std::size_t i = 0; i + 1 < route.size();) {
    std::size_t j = i + 1;
    while (j + 1 < route.size() &&
           space.lineFree(route[i].x, route[i].y, route[j + 1].x, route[j + 1].y))
      ++j;
    out.push_back(route[j]);
    i = j;
  }
  return out;
}

// ---- step 2: the tangent graph ------------------------------------------------------------

// A circle a shortest path may wrap: radius r around a convex corner with one obstacle cell.
// It is only ever touched within the corner's quarter opposite that cell (elsewhere the cell's
// edges are nearer than the corner), so only tangents there count. Corners between two diagonal
// cells never carry a shortest path: their quarters lie inside the other cell.
struct Circle {
  Vec2 c;
  double mid = 0.0;               // rad, the direction of the middle of the quarter
  std::vector<std::uint8_t> cut;  // per kArcStep of the quarter: a point closer than r
};

// A circle travelled counter-clockwise (sigma +1, the corner on the left) or clockwise (-1);
// the start and goal are circles of radius 0.
struct Pivot {
  Vec2 c;
  double r = 0.0;
  int sigma = 0;
};

// The directed common tangent leaving circle a and arriving on circle b, each travelled in its
// own sense: with n the left normal of the direction u, a touch point T of a circle with centre
// c satisfies c = T + sigma r n, so (b.c - a.c) = L u + delta n with delta = sb rb - sa ra.
bool tangentBetween(const Pivot& a, const Pivot& b, Vec2& from, Vec2& to) {
  const Vec2 d = b.c - a.c;
  const double delta = b.sigma * b.r - a.sigma * a.r;
  const double d2 = d.x * d.x + d.y * d.y;
  const double l2 = d2 - delta * delta;
  if (d2 <= 0.0 || l2 < 0.0) return false;
  const double l = std::sqrt(l2);
  const Vec2 u{(l * d.x + delta * d.y) / d2, (l * d.y - delta * d.x) / d2};
  const Vec2 n{-u.y, u.x};
  from = a.c - (a.sigma * a.r) * n;
  to = b.c - (b.sigma * b.r) * n;
  return true;
}

double angleOf(Vec2 v) { return std::atan2(v.y, v.x); }

// a - b wrapped to (-pi, pi].
double angleDiff(double a, double b) {
  double d = std::fmod(a - b, 2.0 * kPi);
  if (d > kPi) d -= 2.0 * kPi;
  if (d <= -kPi) d += 2.0 * kPi;
  return d;
}

// Shortest path from the start to the goal over tangents between the circles and arcs on them
// (Dijkstra over the tangents: each tangent's arrival point is one state).
class TangentGraph {
 public:
  TangentGraph(const SurfaceDistance& s, double radius, Vec2 start, Vec2 goal)
      : s_(s), r_(radius), start_(start), goal_(goal) {}

  // The circles of the corners within `reach` of the route that some point of their quarter
  // keeps r from the surface.
  void addCorners(const std::vector<Vec2>& route, double reach) {
    std::vector<std::pair<double, double>> seen;
    for (std::size_t i = 1; i < route.size(); ++i) {
      for (const auto& corner : s_.convexCornersNear(route[i - 1], route[i], reach)) {
        if (corner.inward.x == 0.0 && corner.inward.y == 0.0) continue;
        const std::pair<double, double> key{corner.at.x, corner.at.y};
        if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
        seen.push_back(key);
        Circle c{corner.at, angleOf(-1.0 * corner.inward), {}};
        bool exposed = false;
        for (int k = 0; k <= kQuarterSteps; ++k) {
          const double a = c.mid - kPi / 4 + k * kArcStep;
          const bool cut = s_.distance(c.c + r_ * Vec2{std::cos(a), std::sin(a)}) < r_ - kArcSlack;
          c.cut.push_back(cut ? 1 : 0);
          exposed = exposed || !cut;
        }
        if (exposed) circles_.push_back(std::move(c));
      }
    }
  }

  // False when the goal cannot be reached over these circles.
  bool solve() {
    buildEdges();
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    best_.assign(edges_.size(), std::numeric_limits<double>::infinity());
    parent_.assign(edges_.size(), kNone);
    for (const std::size_t e : out_[kStartNode]) relax(e, edges_[e].length, kNone, open);
    while (!open.empty()) {
      const auto [f, e] = open.top();
      open.pop();
      const Edge& in = edges_[e];
      const double g = best_[e];
      if (f > g + norm(goal_ - in.to) + 1e-12) continue;  // stale
      if (in.to_node == kGoalNode) {
        goal_edge_ = e;
        return true;
      }
      for (const std::size_t next : out_[in.to_node]) {
        double sweep = 0.0;
        if (!arcClear(in.to_node, in.to, edges_[next].from, sweep)) continue;
        relax(next, g + r_ * sweep + edges_[next].length, e, open);
      }
    }
    return false;
  }

  double length() const { return best_[goal_edge_]; }

  // Start to goal, arcs drawn every kArcStep.
  std::vector<Vec2> points() const {
    std::vector<std::size_t> chain;
    for (std::size_t e = goal_edge_; e != kNone; e = parent_[e]) chain.push_back(e);
    std::reverse(chain.begin(), chain.end());
    std::vector<Vec2> out{start_};
    for (std::size_t i = 0; i < chain.size(); ++i) {
      const Edge& e = edges_[chain[i]];
      out.push_back(e.to);
      if (i + 1 == chain.size()) break;
      const Pivot p = pivot(e.to_node);
      double sweep = 0.0;
      arcClear(e.to_node, e.to, edges_[chain[i + 1]].from, sweep);
      const double a0 = angleOf(e.to - p.c);
      for (double a = kArcStep; a < sweep; a += kArcStep)
        out.push_back(p.c + r_ * Vec2{std::cos(a0 + p.sigma * a), std::sin(a0 + p.sigma * a)});
      out.push_back(edges_[chain[i + 1]].from);
    }
    return out;
  }

 private:
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  static constexpr int kQuarterSteps = 157;  // pi/2 in kArcStep
  // Quarter points may sit a rounding error inside r (the corner's own edges are at exactly r).
  static constexpr double kArcSlack = 1e-9;
  // Nodes: 0 start, 1 goal, 2 + 2k (+1) circle k clockwise (counter-clockwise).
  static constexpr std::size_t kStartNode = 0, kGoalNode = 1;

  struct Edge {
    std::size_t to_node;
    Vec2 from, to;  // leaves its node at `from`, arrives at `to`
    double length;
  };

  Pivot pivot(std::size_t node) const {
    if (node == kStartNode) return {start_, 0.0, 0};
    if (node == kGoalNode) return {goal_, 0.0, 0};
    const std::size_t k = (node - 2) / 2;
    return {circles_[k].c, r_, (node - 2) % 2 == 1 ? 1 : -1};
  }

  // A touch point within the circle's quarter (and the start and goal, which have none).
  bool inQuarter(std::size_t node, Vec2 t) const {
    if (node < 2) return true;
    const Circle& c = circles_[(node - 2) / 2];
    return std::abs(angleDiff(angleOf(t - c.c), c.mid)) <= kPi / 4 + 1e-9;
  }

  // From arriving at `in` to leaving at `out` on the node's circle, in its sense: within the
  // quarter, so at most a quarter turn, and past no cut point.
  bool arcClear(std::size_t node, Vec2 in, Vec2 out, double& sweep) const {
    sweep = 0.0;
    if (node < 2) return true;
    const Circle& c = circles_[(node - 2) / 2];
    const int sigma = pivot(node).sigma;
    const double a = angleDiff(angleOf(in - c.c), c.mid), b = angleDiff(angleOf(out - c.c), c.mid);
    sweep = sigma * (b - a);
    if (sweep < -1e-12) return false;
    sweep = std::max(0.0, sweep);
    const auto step = [&](double angle) {
      return std::clamp(static_cast<int>(std::lround((angle + kPi / 4) / kArcStep)), 0,
                        kQuarterSteps);
    };
    for (int k = std::min(step(a), step(b)) + 1; k < std::max(step(a), step(b)); ++k)
      if (c.cut[static_cast<std::size_t>(k)] != 0) return false;
    return true;
  }

  void addEdge(std::size_t from_node, std::size_t to_node) {
    Vec2 from, to;
    if (!tangentBetween(pivot(from_node), pivot(to_node), from, to)) return;
    if (!inQuarter(from_node, from) || !inQuarter(to_node, to)) return;
    if (!s_.segmentClear(from, to, r_ - kSlack)) return;
    out_[from_node].push_back(edges_.size());
    edges_.push_back({to_node, from, to, norm(to - from)});
  }

  void buildEdges() {
    const std::size_t nodes = 2 + 2 * circles_.size();
    out_.assign(nodes, {});
    addEdge(kStartNode, kGoalNode);
    for (std::size_t a = 2; a < nodes; ++a) {
      addEdge(kStartNode, a);
      addEdge(a, kGoalNode);
      for (std::size_t b = 2; b < nodes; ++b)
        if ((a - 2) / 2 != (b - 2) / 2) addEdge(a, b);
    }
  }

  template <class Queue>
  void relax(std::size_t e, double g, std::size_t from, Queue& open) {
    if (g >= best_[e]) return;
    best_[e] = g;
    parent_[e] = from;
    open.push({g + norm(goal_ - edges_[e].to), e});
  }

  const SurfaceDistance& s_;
  double r_;
  Vec2 start_, goal_;
  std::vector<Circle> circles_;
  std::vector<Edge> edges_;
  std::vector<std::vector<std::size_t>> out_;  // per node, the edges leaving it
  std::vector<double> best_;
  std::vector<std::size_t> parent_;
  std::size_t goal_edge_ = kNone;
};

// Length along the polyline to its first point within `tolerance` of its last point.
double lengthToRegion(const std::vector<Vec2>& p, double tolerance) {
  const Vec2 goal = p.back();
  double s = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Vec2 a = p[i - 1], d = p[i] - p[i - 1];
    const Vec2 m = a - goal;
    if (norm(m) <= tolerance) return s;
    const double qa = d.x * d.x + d.y * d.y, qb = 2.0 * (m.x * d.x + m.y * d.y);
    const double qc = m.x * m.x + m.y * m.y - tolerance * tolerance;
    const double disc = qb * qb - 4.0 * qa * qc;
    if (qa > 0.0 && disc >= 0.0) {
      const double t = (-qb - std::sqrt(disc)) / (2.0 * qa);
      if (t >= 0.0 && t <= 1.0) return s + t * std::sqrt(qa);
    }
    s += std::sqrt(qa);
  }
  return s;
}

ReferencePath noPath(std::string why) {
  ReferencePath r;
  r.length = r.length_to_goal = kNaN;
  r.failure = std::move(why);
  return r;
}

std::vector<Vec2> routeFor(const SurfaceDistance& s, const DistanceField* centres, Vec2 start,
                           Vec2 goal, double radius) {
  Cell from, to;
  s.cellOf(start, from.x, from.y);
  s.cellOf(goal, to.x, to.y);
  // Cells whose centre keeps r first; if the disc's route squeezes between cell centres, cells
  // that reach into its free space (the band then pushes the route clear, or finds it is not).
  const double half_diagonal = s.resolution() * std::numbers::sqrt2 / 2.0;
  for (const double clearance : {radius, radius - half_diagonal}) {
    CellSpace space(s, centres, clearance);
    if (!space.inside(from.x, from.y) || !space.inside(to.x, to.y)) return {};
    space.force(from.x, from.y);
    space.force(to.x, to.y);
    const std::vector<Cell> route = cellRoute(space, from, to);
    if (route.empty()) continue;
    std::vector<Vec2> points{start};
    const std::vector<Cell> pulled = pulledRoute(space, route);
    for (std::size_t i = 1; i + 1 < pulled.size(); ++i)
      points.push_back(s.cellCentre(pulled[i].x, pulled[i].y));
    points.push_back(goal);
    return points;
  }
  return {};
}

}  // namespace

ReferencePath shortestDiscPath(const SurfaceDistance& surface, Vec2 start, Vec2 goal,
                               const ReferencePathDef& def, const DistanceField* centres) {
  if (surface.distance(start) < def.radius)
    return noPath("the robot's disc at the start overlaps an obstacle");
  if (surface.distance(goal) < def.radius)
    return noPath("the robot's disc at the goal overlaps an obstacle");
  ReferencePath out;
  if (norm(goal - start) == 0.0 || surface.segmentClear(start, goal, def.radius)) {
    out.points = {start, goal};
  } else {
    const std::vector<Vec2> route = routeFor(surface, centres, start, goal, def.radius);
    if (route.empty()) return noPath("no collision-free route for the robot's disc");
    // The corridor around the route holds every corner the shortest path in the route's way
    // around the obstacles wraps; a wider one is tried if it is cut off.
    bool solved = false;
    for (const double reach : {def.radius + 0.3, def.radius + 1.5}) {
      TangentGraph graph(surface, def.radius, start, goal);
      graph.addCorners(route, reach);
      if (!graph.solve()) continue;
      out.points = graph.points();
      out.length_to_goal = graph.length();
      solved = true;
      break;
    }
    if (!solved) return noPath("no tangent path for the robot's disc along its cell route");
  }
  // The drawn arcs are chords (1e-9 m short each); the graph's own length is exact.
  const double drawn = polylineLength(out.points);
  if (out.points.size() == 2) out.length_to_goal = drawn;
  out.length = out.length_to_goal - (drawn - lengthToRegion(out.points, def.goal_tolerance));
  return out;
}

}  // namespace mrpb
