#pragma once
/// The critical entities that quantization must keep separate and uncollapsed (paper §3.1,
/// §4.1): feature nodes, curves and surfaces; in fixed-singularity mode also the interior
/// singular curves and singular nodes. Each T-mesh element is owned by at most one entity (the
/// lowest-dimensional one containing it).

#include <cstdint>
#include <vector>

#include "flexhex/analysis/map_analysis.hpp"
#include "flexhex/tmesh/tmesh.hpp"

namespace flexhex::quant {

using core::ArcId;
using core::NodeId;
using core::PatchId;

/// How singularities are treated (paper §6.1).
enum class SingularityMode : std::uint8_t {
  kFixed,     ///< singular curves and nodes are critical, like features (previous work)
  kFlexible,  ///< singularities may move, collapse and merge (the paper)
  kPadded,    ///< flexible, but interior singularities may not merge into the boundary
};

enum class EntityKind : std::uint8_t {
  kFeatureNode,
  kFeatureCurve,
  kFeatureSurface,
  kSingularNode,
  kSingularCurve
};

std::string_view toString(EntityKind kind);

struct CriticalEntity {
  EntityKind kind;
  /// Elements owned by the entity.
  std::vector<NodeId> nodes;
  std::vector<ArcId> arcs;
  std::vector<PatchId> patches;
  /// Entities sharing part of their closure with this one (sorted, includes itself).
  std::vector<std::uint32_t> adjacent;
  [[nodiscard]] bool isCurve() const {
    return kind == EntityKind::kFeatureCurve || kind == EntityKind::kSingularCurve;
  }
};

inline constexpr std::int32_t kNoEntity = -1;

struct CriticalEntities {
  std::vector<CriticalEntity> entities;
  core::IdVector<NodeId, std::int32_t> ownerOfNode;
  core::IdVector<ArcId, std::int32_t> ownerOfArc;
  core::IdVector<PatchId, std::int32_t> ownerOfPatch;

  [[nodiscard]] bool areAdjacent(std::int32_t a, std::int32_t b) const;
};

CriticalEntities findCriticalEntities(const tmesh::TMesh& tm, SingularityMode mode);

}  // namespace flexhex::quant
