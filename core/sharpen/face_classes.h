// Face geometry and face classes (see sharpen.h): each face's unit normal, centroid and area,
// and, for a threshold angle, its sharp edges and its class: fixed, chamfer (across a rounded
// feature), smooth (flat or joined to a flat face) or flat (no sharp edge). A pass classifies
// the faces once, and again, face by face, around the vertices it moved.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "mesh/indexed_mesh.h"
#include "sharpen/topology.h"

namespace sww::sharpening {

struct FaceGeometry {
  std::vector<glm::dvec3> unit_normal, centroid;
  std::vector<double> area2;  // twice the area
};

// Each face's normal, centroid and area; a face without area becomes fixed in `topo`.
FaceGeometry face_geometry(const std::vector<glm::dvec3>& p, const std::vector<Triangle>& triangles,
                           Topology& topo);

// The geometry again after `moved` vertices moved: only their faces change.
void update_face_geometry(const std::vector<glm::dvec3>& p, const std::vector<Triangle>& triangles,
                          const std::vector<uint32_t>& moved, FaceGeometry& g, Topology& topo);

// Per face: a chamfer face (see sharpen.h), smooth (flat or joined to a flat face), or fixed.
// Only flat faces give the sides their planes: a smooth face that leans against a feature tilts
// them.
enum : uint8_t { kFixed = 0, kChamfer = 1, kSmooth = 2, kFlat = 3 };

struct FaceClasses {
  std::vector<uint8_t> sharp;  // per corner: its edge is a sharper turn than the threshold
  std::vector<uint8_t> flat;   // per face: no sharp edge, not fixed
  std::vector<uint8_t> kind;   // per face: kFixed, kChamfer, kSmooth or kFlat
};

// The classes of every face for a threshold whose cosine is cos_t (an edge is sharp when its
// two unit normals' dot product is below it).
FaceClasses classify_faces(const Topology& topo, const FaceGeometry& g, double cos_t);

// The classes again after `moved` vertices moved, as classify_faces() would find them: only
// the faces around them turned, which changes the sharpness of their edges, the flatness of
// those faces and their neighbours, and the kind of those and the next neighbours.
void reclassify_faces(const Topology& topo, const FaceGeometry& g, double cos_t,
                      const std::vector<uint32_t>& moved, FaceClasses& classes);

}  // namespace sww::sharpening
