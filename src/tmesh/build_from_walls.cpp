#include "flexhex/tmesh/build_from_walls.hpp"

#include "build_detail.hpp"

namespace flexhex::tmesh {

TMesh buildFromWalls(const mesh::SeamlessMap& map, const analysis::MapAnalysis& analysis,
                     const BuildOptions& options) {
  TMesh tm;
  detail::BuildContext ctx{map, analysis, options, tm, {}, {}, {}, {}};
  detail::buildBlocks(ctx);
  detail::buildPatches(ctx);
  detail::buildArcsAndNodes(ctx);
  detail::buildIncidences(ctx);
  tm.side0HalfFace = std::move(ctx.side0HalfFace);
  return tm;
}

}  // namespace flexhex::tmesh
