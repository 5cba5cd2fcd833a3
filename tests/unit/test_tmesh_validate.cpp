// tmesh::validate must be able to fail: every corruption of a valid complex is reported.
#include "tmesh_test_support.hpp"

using namespace tmesh_test;

// ---- validation must be able to fail -----------------------------------------------------------

namespace {

struct Mutation {
  std::string name;
  std::function<void(TMesh&)> apply;
};

/// Number of problems validate() finds after one corruption of a copy of base's T-mesh.
std::size_t problemsAfter(const Built& base, const Mutation& m) {
  TMesh copy = base.tm;
  m.apply(copy);
  const tm::ValidationReport r = tm::validate(base.map, base.analysis, copy);
  EXPECT_EQ(r.ok(), r.count == 0);
  EXPECT_LE(r.problems.size(), r.count);
  if (r.count > 0) {
    try {
      tm::validateOrThrow(base.map, base.analysis, copy);
      ADD_FAILURE() << m.name << ": validateOrThrow did not throw";
    } catch (const flexhex::core::Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidStructure);
    }
  }
  return r.count;
}

PatchId firstInteriorPatch(const TMesh& t) {
  for (PatchId p : t.patches.ids())
    if (!t.patches[p].isBoundary()) return p;
  return PatchId::invalid();
}

PatchId firstBoundaryPatch(const TMesh& t) {
  for (PatchId p : t.patches.ids())
    if (t.patches[p].isBoundary()) return p;
  return PatchId::invalid();
}

ArcId firstArcWhere(const TMesh& t, const std::function<bool(const Arc&)>& pred) {
  for (ArcId a : t.arcs.ids())
    if (pred(t.arcs[a])) return a;
  return ArcId::invalid();
}

/// The T-junction complex: 3 blocks, interior patches, patch sides made of two arcs.
const Built& tjunctionBase() {
  static const Built b = build(halfPlaneBox());
  return b;
}

/// A single block 3×3×3: has vertices, edges and faces strictly inside (on no wall).
const Built& solidBase() {
  static const Built b = build(wallBox(3, 3, 3, 1));
  return b;
}

}  // namespace

TEST(TMeshValidate, BaseComplexesAreValid) {
  expectSound(tjunctionBase());
  expectSound(solidBase());
}

TEST(TMeshValidate, ReportsEveryCorruption) {
  const Built& base = tjunctionBase();
  const TMesh& t0 = base.tm;
  const PatchId inner = firstInteriorPatch(t0);
  const PatchId outer = firstBoundaryPatch(t0);
  ASSERT_TRUE(inner.isValid() && outer.isValid());
  const ArcId singular = firstArcWhere(t0, [](const Arc& a) { return a.singularIndex != 0; });
  const ArcId regular = firstArcWhere(t0, [](const Arc& a) { return a.singularIndex == 0; });
  const ArcId feature = firstArcWhere(t0, [](const Arc& a) { return a.isFeature(); });
  const ArcId longArc = firstArcWhere(t0, [](const Arc& a) { return a.edges.size() >= 2; });
  ASSERT_TRUE(singular.isValid() && regular.isValid() && feature.isValid() && longArc.isValid());
  // A patch side made of two arcs, and a patch whose sides 0 and 1 are single arcs.
  PatchId twoArcPatch = PatchId::invalid();
  std::size_t twoArcSide = 0;
  PatchId simplePatch = PatchId::invalid();
  for (PatchId p : t0.patches.ids()) {
    const Patch& patch = t0.patches[p];
    for (std::size_t s = 0; s < 4; ++s) {
      if (patch.sides[s].size() >= 2 && !twoArcPatch.isValid()) {
        twoArcPatch = p;
        twoArcSide = s;
      }
    }
    if (patch.sides[0].size() == 1 && patch.sides[1].size() == 1 && !simplePatch.isValid())
      simplePatch = p;
  }
  ASSERT_TRUE(twoArcPatch.isValid() && simplePatch.isValid());
  // A tet of block 0 and a different block.
  const TetId tet = t0.blocks[BlockId(0)].tets.front();
  const BlockId otherBlock(1);
  // A vertex that is no node, a singular tet edge.
  VertexId nonNode = VertexId::invalid();
  for (VertexId v : base.map.mesh.vertices())
    if (!t0.nodeOfVertex[v].isValid()) nonNode = v;
  ASSERT_TRUE(nonNode.isValid());
  const EdgeId singularEdge = t0.arcs[singular].edges.front();

  const std::vector<Mutation> mutations{
      {"arc length changed", [&](TMesh& t) { t.arcs[ArcId(0)].length += 1; }},
      {"arc length halved", [&](TMesh& t) { t.arcs[longArc].length /= 2; }},
      {"two arcs of a patch side swapped",
       [&](TMesh& t) {
         auto& side = t.patches[twoArcPatch].sides[twoArcSide];
         std::swap(side[0], side[1]);
       }},
      {"arcs of two patch sides swapped",
       [&](TMesh& t) {
         auto& p = t.patches[simplePatch];
         std::swap(p.sides[0][0], p.sides[1][0]);
       }},
      {"side arc orientation flipped",
       [&](TMesh& t) {
         auto& sa = t.patches[simplePatch].sides[0][0];
         sa.forward = !sa.forward;
       }},
      {"patch transition translated",
       [&](TMesh& t) {
         auto& p = t.patches[inner];
         p.transition = p.transition.then(Transition(Rotation::identity(), Vec3Q(1, 0, 0)));
       }},
      {"patch transition rotated",
       [&](TMesh& t) {
         auto& p = t.patches[inner];
         p.transition = p.transition.then(
             Transition(Rotation::aboutAxis(Direction(Axis::kW, true), 1), Vec3Q(0, 0, 0)));
       }},
      {"patch width changed", [&](TMesh& t) { t.patches[simplePatch].width += 1; }},
      {"patch halves swapped",
       [&](TMesh& t) {
         auto& p = t.patches[inner];
         std::swap(p.blocks[0], p.blocks[1]);
         std::swap(p.blockPatch[0], p.blockPatch[1]);
       }},
      {"block box max moved", [&](TMesh& t) { t.blocks[BlockId(0)].boxMax[0] += 1; }},
      {"block box min moved", [&](TMesh& t) { t.blocks[BlockId(0)].boxMin[2] -= Rational(1, 2); }},
      {"tet dropped from a block", [&](TMesh& t) { t.blocks[BlockId(0)].tets.pop_back(); }},
      {"tet mapped to another block", [&](TMesh& t) { t.blockOfTet[tet] = otherBlock; }},
      {"tet chart shifted",
       [&](TMesh& t) {
         t.tetToBlock.set(tet,
                          t.tetToBlock[tet].then(Transition(Rotation::identity(), Vec3Q(0, 0, 1))));
       }},
      {"singular arc relabelled regular", [&](TMesh& t) { t.arcs[singular].singularIndex = 0; }},
      {"regular arc relabelled singular", [&](TMesh& t) { t.arcs[regular].singularIndex = 1; }},
      {"feature arc loses its curve",
       [&](TMesh& t) { t.arcs[feature].featureCurve = flexhex::core::FeatureCurveId::invalid(); }},
      {"singular edge detached from its arc",
       [&](TMesh& t) { t.arcOfEdge[singularEdge] = ArcId::invalid(); }},
      {"arc shortened by one edge",
       [&](TMesh& t) {
         t.arcs[longArc].edges.pop_back();
         t.arcs[longArc].vertices.pop_back();
       }},
      {"node moved to another vertex", [&](TMesh& t) { t.nodes[NodeId(0)].vertex = nonNode; }},
      {"block corners swapped",
       [&](TMesh& t) {
         auto& c = t.blocks[BlockId(0)].corners;
         std::swap(c[0], c[7]);
       }},
      {"block arc direction reversed",
       [&](TMesh& t) {
         auto& ba = t.blocks[BlockId(0)].arcs[0];
         ba.direction = ba.direction.opposite();
       }},
      {"block node position moved",
       [&](TMesh& t) { t.blocks[BlockId(0)].nodes[0].position[0] += 1; }},
      {"box edge emptied", [&](TMesh& t) { t.blocks[BlockId(0)].boxEdges[0].clear(); }},
      {"patch dropped from a box side",
       [&](TMesh& t) {
         for (auto& side : t.blocks[BlockId(0)].boxSides) {
           if (!side.empty()) {
             side.pop_back();
             return;
           }
         }
       }},
  };
  for (const Mutation& m : mutations) {
    SCOPED_TRACE(m.name);
    EXPECT_GT(problemsAfter(base, m), 0u) << m.name << " was not detected";
  }
}

// Corruptions of the embedding maps and of per-block incidences that the documented invariants
// (validate.hpp: "the embedding maps ... agree both ways", "each block's incidences are
// consistent") cover.

TEST(TMeshValidate, ReportsAFaceMissingFromItsPatch) {
  const Built& base = solidBase();
  const Mutation m{"face dropped from its patch (patchOfFace still names the patch)",
                   [](TMesh& t) { t.patches[PatchId(0)].faces.pop_back(); }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsAStrayNodeOfVertex) {
  const Built& base = solidBase();
  const VertexId inside = syn::vertexAt(base.map.mesh, 1, 1, 1);
  ASSERT_FALSE(base.map.mesh.isBoundary(inside));
  const Mutation m{"inner vertex mapped to node 0",
                   [&](TMesh& t) { t.nodeOfVertex[inside] = NodeId(0); }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsAStrayArcOfEdge) {
  const Built& base = solidBase();
  const EdgeId inside = syn::edgeAt(base.map.mesh, Vec3d(1, 1, 1), Vec3d(2, 1, 1));
  ASSERT_FALSE(base.map.mesh.isBoundary(inside));
  const Mutation m{"inner edge mapped to arc 0", [&](TMesh& t) { t.arcOfEdge[inside] = ArcId(0); }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsAStrayPatchOfFace) {
  const Built& base = solidBase();
  const auto inner = syn::planeFaces(base.map.mesh, 0, 1);
  ASSERT_FALSE(inner.empty());
  const FaceId f = inner.front();
  const Mutation m{"inner face mapped to patch 0",
                   [&](TMesh& t) { t.patchOfFace[f] = PatchId(0); }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsANonIdentityBoundaryPatchTransition) {
  const Built& base = solidBase();
  const Mutation m{"boundary patch transition shifted", [](TMesh& t) {
                     t.patches[PatchId(0)].transition =
                         Transition(Rotation::identity(), Vec3Q(1, 0, 0));
                   }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsSwappedBoxEdgeArcLists) {
  const Built& base = solidBase();
  const Mutation m{"box edges 0 and 1 swapped", [](TMesh& t) {
                     auto& e = t.blocks[BlockId(0)].boxEdges;
                     std::swap(e[0], e[1]);
                   }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsAPatchOnTheWrongBoxSide) {
  const Built& base = solidBase();
  const Mutation m{"block patch side flipped", [](TMesh& t) {
                     auto& bp = t.blocks[BlockId(0)].patches[0];
                     bp.side = bp.side.opposite();
                   }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsACorruptHalfOneFrame) {
  const Built& base = tjunctionBase();
  const PatchId p = firstInteriorPatch(base.tm);
  ASSERT_TRUE(p.isValid());
  const Mutation m{"half-1 frame direction reversed", [&](TMesh& t) {
                     const Patch& patch = t.patches[p];
                     auto& bp1 = t.blocks[patch.blocks[1]].patches[patch.blockPatch[1]];
                     bp1.dirS = bp1.dirS.opposite();
                   }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}

TEST(TMeshValidate, ReportsWrongArcPatchLists) {
  const Built& base = solidBase();
  const Mutation m{"arc patch list changed", [](TMesh& t) {
                     auto& ps = t.arcs[ArcId(0)].patches;
                     ps.pop_back();
                   }};
  const std::size_t found = problemsAfter(base, m);
  EXPECT_GT(found, 0u);
}
