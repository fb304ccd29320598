#ifndef sulcus_morph_geodesic_depth_h
#define sulcus_morph_geodesic_depth_h

#include <sulcus/surface/triangle_mesh.h>

#include <vector>

namespace sulcus
{
  /**
   * Geodesic sulcal depth: how far a point lies from the outer surface when
   * one may only walk on the cortex. The straight distance to the convex
   * hull (the Euclidean depth) measures the fundus of a narrow sulcus and a
   * point on the lip of a wide one alike when they are as far from the
   * hull; the geodesic depth follows the sulcal wall down, so it tells a
   * fundus from a flank.
   *
   * The vertices whose Euclidean depth is at most @p band are the outer
   * reference surface; each starts at its Euclidean depth, and the depth of
   * every other vertex is the smallest of start + distance along the
   * surface over them, computed by fast marching on the triangles
   * (Kimmel & Sethian 1998: the linear front through two accepted vertices
   * of a triangle where it arrives from inside the triangle, the edge
   * distance otherwise), first-order accurate in the mesh size. A
   * connected component without a vertex in the band starts from its
   * shallowest vertex. @p euclidean has one value per vertex.
   */
  std::vector<double>
  geodesic_depth(const TriangleMesh        &mesh,
                 const std::vector<double> &euclidean,
                 double                     band);
} // namespace sulcus

#endif
