// Must NOT compile: an array indexed by VertexId is indexed with a TetId.
#include "flexhex/core/id_vector.hpp"

int main() {
  flexhex::core::IdVector<flexhex::core::VertexId, int> perVertex(4);
  return perVertex[flexhex::core::TetId(0)];
}
