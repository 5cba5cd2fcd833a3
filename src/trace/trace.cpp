// Tracing the motorcycle complex: seeds, fronts, toroidal cuts, and the refined map.
#include "flexhex/trace/trace.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "flexhex/core/error.hpp"
#include "flexhex/core/stopwatch.hpp"
#include "reduce.hpp"
#include "refinable_mesh.hpp"
#include "wall_tracer.hpp"

namespace flexhex::trace {

namespace {

using core::Rational;
using detail::Index;
using detail::kNone;
using detail::RefinableMesh;
using detail::ToroidalWitness;

/// Blocks = live tets connected across non-wall faces, each charted by composing transitions.
/// `witnesses` gets one entry per block whose charts disagree (toroidal).
detail::BlockCharting findBlocks(const RefinableMesh& mesh,
                                 std::vector<detail::ToroidalWitness>& witnesses) {
  witnesses.clear();
  detail::BlockCharting ch;
  ch.blockOf.assign(mesh.numTets(), kNone);
  ch.toBlock.assignIdentity(mesh.numTets());
  std::vector<Index> stack;
  for (Index seed = 0; seed < mesh.numTets(); ++seed) {
    if (!mesh.alive(seed) || ch.blockOf[seed] != kNone) continue;
    const Index b = static_cast<Index>(ch.blocks++);
    ch.blockOf[seed] = b;
    stack.assign(1, seed);
    bool reported = false;
    while (!stack.empty()) {
      const Index t = stack.back();
      stack.pop_back();
      const auto tv = mesh.tetVertices(t);
      for (int f = 0; f < 4; ++f) {
        const auto& fc = mesh::kFaceCorners[static_cast<std::size_t>(f)];
        const Index a = tv[fc[0]], bb = tv[fc[1]], c = tv[fc[2]];
        if (mesh.isWall(a, bb, c)) continue;
        const Index u = mesh.tetAcross(a, bb, c, t);
        if (u == kNone) continue;
        const core::TetId tu(u), tt(t);
        // Across most faces the charts agree: u gets t's transition, no rational arithmetic.
        const bool sameChart = mesh.isIdentity(mesh.chart(u), mesh.chart(t));
        if (ch.blockOf[u] == kNone) {
          ch.blockOf[u] = b;
          if (sameChart) {
            ch.toBlock.copy(tu, tt);
          } else {
            ch.toBlock.set(tu, mesh.transition(mesh.chart(u), mesh.chart(t)).then(ch.toBlock[tt]));
          }
          stack.push_back(u);
          continue;
        }
        if (reported) continue;
        if (sameChart ? ch.toBlock.sameAs(tu, tt)
                      : ch.toBlock.equals(
                            tu, mesh.transition(mesh.chart(u), mesh.chart(t)).then(ch.toBlock[tt])))
          continue;
        const core::Transition candidate =
            mesh.transition(mesh.chart(u), mesh.chart(t)).then(ch.toBlock[tt]);
        // Going around the loop maps the block chart by this; cut across its translation.
        const core::Transition loop = ch.toBlock[tu].inverse().then(candidate);
        int axis = 0;
        Rational best = 0;
        for (int i = 0; i < 3; ++i) {
          const Rational m = abs(loop.translation()[static_cast<std::size_t>(i)]);
          if (m > best) {
            best = m;
            axis = i;
          }
        }
        const core::Direction inU = ch.toBlock.rotation(tu).inverse().apply(
            core::Direction(core::axisFromIndex(axis), true));
        witnesses.push_back({u, core::axisIndex(inU.axis())});
        reported = true;
      }
    }
  }
  return ch;
}

void markInitialWalls(const mesh::SeamlessMap& map, const analysis::MapAnalysis& analysis,
                      RefinableMesh& rm) {
  const mesh::TetMesh& m = map.mesh;
  const auto corners = [&](core::FaceId f) { return m.faceVertices(f); };
  for (core::FaceId f : m.faces()) {
    if (!m.isBoundary(f)) continue;
    const auto v = corners(f);
    rm.faceAttrOrInsert(v[0].index(), v[1].index(), v[2].index()).wall = true;
  }
  for (core::FaceId f : map.features.faces) {
    const auto v = corners(f);
    detail::FaceAttr& attr = rm.faceAttrOrInsert(v[0].index(), v[1].index(), v[2].index());
    attr.wall = true;
    attr.explicitFeature = true;
  }
  for (core::EdgeId e : analysis.singularities.edges) {
    const auto v = m.edgeVertices(e);
    rm.setEdgeFlags(v[0].index(), v[1].index(), detail::kEdgeBlocking);
  }
  for (core::EdgeId e : analysis.features.edges) {
    const auto v = m.edgeVertices(e);
    rm.setEdgeFlags(v[0].index(), v[1].index(), detail::kEdgeBlocking);
  }
  for (core::EdgeId e : map.features.edges) {
    const auto v = m.edgeVertices(e);
    rm.setEdgeFlags(v[0].index(), v[1].index(), detail::kEdgeExplicitFeature);
  }
}

/// Feature vertices that no singular or feature edge touches: walls must pass through them
/// so that they become T-mesh nodes.
std::vector<core::VertexId> isolatedFeatureVertices(const mesh::SeamlessMap& map,
                                                    const analysis::MapAnalysis& analysis) {
  std::vector<core::VertexId> out;
  for (core::VertexId v : analysis.features.vertices) {
    bool onCurve = false;
    for (core::EdgeId e : map.mesh.vertexEdges(v))
      onCurve = onCurve || analysis.features.isFeature(e) || analysis.singularities.isSingular(e);
    if (!onCurve) out.push_back(v);
  }
  return out;
}

mesh::SeamlessMap buildRefinedMap(const mesh::SeamlessMap& input, const RefinableMesh& rm) {
  core::IdVector<core::VertexId, core::Vec3d> positions;
  for (Index v = 0; v < rm.numVertices(); ++v) positions.push_back(rm.position(v));
  core::IdVector<core::TetId, mesh::TetVertices> tets;
  mesh::ParamStore params;
  for (Index t = 0; t < rm.numTets(); ++t) {
    if (!rm.alive(t)) continue;
    mesh::TetVertices tv;
    for (int c = 0; c < 4; ++c) tv[c] = core::VertexId(rm.tetVertices(t)[c]);
    tets.push_back(tv);
    params.push_back(rm.params(t));
  }
  mesh::SeamlessMap out;
  out.mesh = mesh::TetMesh(std::move(positions), std::move(tets));
  out.params = std::move(params);
  mesh::refreshDoubleParams(out);
  out.exactSyntax = true;
  out.hasWallSection = true;
  out.source = input.source;
  out.features.vertices = input.features.vertices;

  std::vector<std::pair<core::FaceId, double>> walls;
  for (const auto& [key, attr] : rm.faces()) {
    const core::FaceId f = out.mesh.findFace(core::VertexId(key.v[0]), core::VertexId(key.v[1]),
                                             core::VertexId(key.v[2]));
    if (!f.isValid()) continue;  // attributes of faces that were split away are erased
    if (attr.wall) walls.emplace_back(f, attr.distance);
    if (attr.explicitFeature) out.features.faces.push_back(f);
  }
  std::sort(walls.begin(), walls.end());
  for (const auto& [f, d] : walls) {
    out.walls.push_back(f);
    out.wallDistances.push_back(d);
  }
  for (const auto& [key, flags] : rm.edges()) {
    if (!(flags & detail::kEdgeExplicitFeature)) continue;
    const core::EdgeId e = out.mesh.findEdge(core::VertexId(static_cast<Index>(key >> 32)),
                                             core::VertexId(static_cast<Index>(key & 0xffffffffu)));
    core::require(e.isValid(), "trace: a refined feature edge is not an edge of the mesh");
    out.features.edges.push_back(e);
  }
  std::sort(out.features.edges.begin(), out.features.edges.end());
  std::sort(out.features.faces.begin(), out.features.faces.end());
  return out;
}

}  // namespace

TraceResult traceMotorcycleComplex(const mesh::SeamlessMap& map,
                                   const analysis::MapAnalysis& analysis,
                                   const TraceOptions& options) {
  core::Stopwatch watch;
  if (!analysis.transitions.isExact()) {
    throw core::Error(core::ErrorCode::kNotSeamless,
                      "trace: the map is not exactly seamless (sanitize it first)",
                      {map.source, 0});
  }
  RefinableMesh rm(map, analysis);
  markInitialWalls(map, analysis, rm);
  detail::WallTracer tracer(rm);
  for (core::EdgeId e : analysis.singularities.edges) {
    const auto v = map.mesh.edgeVertices(e);
    tracer.seedEdge(v[0].index(), v[1].index());
  }
  for (core::EdgeId e : analysis.features.edges) {
    if (analysis.singularities.isSingular(e)) continue;
    const auto v = map.mesh.edgeVertices(e);
    tracer.seedEdge(v[0].index(), v[1].index());
  }
  for (core::VertexId v : isolatedFeatureVertices(map, analysis)) tracer.seedVertex(v.index());

  const auto maxTets = static_cast<std::size_t>(options.maxRefinementFactor *
                                                static_cast<double>(map.mesh.numTets()));
  const auto guard = [&](bool ok) {
    if (!ok) {
      throw core::Error(core::ErrorCode::kUnsupported,
                        "trace: refinement exceeds " + std::to_string(maxTets) +
                            " tets (maxRefinementFactor); the walls do not close",
                        {map.source, 0});
    }
  };
  guard(tracer.propagate(maxTets));

  TraceReport report;
  std::vector<ToroidalWitness> witnesses;
  report.blocks = findBlocks(rm, witnesses).blocks;
  // One cut at a time: a cut crosses walls, so it may sever other toroidal blocks too.
  while (!witnesses.empty()) {
    if (report.toroidalCuts >= options.maxToroidalCuts) {
      throw core::Error(core::ErrorCode::kUnsupported,
                        "trace: " + std::to_string(witnesses.size()) +
                            " toroidal block(s) left after " + std::to_string(report.toroidalCuts) +
                            " extra walls (maxToroidalCuts)",
                        {map.source, 0});
    }
    const ToroidalWitness w = witnesses.front();
    Rational centre = 0;
    const mesh::TetParams wp = rm.params(w.tet);
    for (int c = 0; c < 4; ++c) centre += wp[c][w.axis];
    centre /= 4;
    tracer.setCrossWalls(true);
    tracer.seedCut(w.tet, w.axis, centre);
    ++report.toroidalCuts;
    guard(tracer.propagate(maxTets));
    tracer.setCrossWalls(false);
    report.blocks = findBlocks(rm, witnesses).blocks;
  }
  if (options.reduce) {
    // Rounds until one merges nothing; that round's charting gives the final count.
    for (;;) {
      const detail::BlockCharting charting = findBlocks(rm, witnesses);
      core::require(witnesses.empty(), "trace: merging blocks made one toroidal");
      const std::size_t merged = detail::mergeBoxPairs(rm, charting);
      if (merged == 0) {
        report.blocks = charting.blocks;
        break;
      }
      report.mergedBlocks += merged;
    }
  }

  TraceResult result;
  result.map = buildRefinedMap(map, rm);
  report.inputTets = map.mesh.numTets();
  report.refinedTets = result.map.mesh.numTets();
  report.edgeSplits = rm.numSplits();
  report.seedFaces = tracer.counts().seedFaces;
  report.frontsPopped = tracer.counts().popped;
  report.frontsStopped = tracer.counts().stopped;
  report.wallFaces = result.map.walls.size();
  report.seconds = watch.seconds();
  result.report = report;
  return result;
}

}  // namespace flexhex::trace
