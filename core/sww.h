// sww.h: the front door of the SwingWrapper library, the one core header that the applications
// (app/cli, app/viewer) include. It gathers the public module headers; everything else in core/
// (corner table, Edgebreaker state machine, range coder, byte I/O, BVH, OpenMesh adapters) is
// the library's own business and may change without notice.
//
// What it provides, by module header (each documents its functions):
//   common/status.h             Status, StatusCode, Result<T>, SWW_RETURN_IF_ERROR
//   common/file_io.h            read_file(), write_file_atomic()
//   mesh/indexed_mesh.h         IndexedMesh, Triangle: the mesh every function takes
//   mesh/mesh_io.h              load_mesh(), save_mesh(), LoadOptions, SaveOptions, and from
//                               mesh/mesh_validate.h MeshReport, TopologyInfo, validate_mesh()
//   mesh/mesh_measures.h        surface_area(), bounding_box_diagonal()
//   bitstream/container.h       the .swg container: parse_container(), parse_container_header(),
//                               ContainerMode, container_mode_name(), kContainerHeaderSize
//   edgebreaker/clers.h         Clers, kNumClersSymbols, clers_char()
//   geometry/dihedral.h         kMinAngleBits, kMaxAngleBits: the range of angle bits
//   geometry/lift.h             the decoder's lift: apply_lift(), lift_strength(), kLiftSteps
//   geometry/denoise.h          the decoder's denoiser: denoise_mesh(), denoise_params()
//   sharpen/sharpen.h           the decoder's sharpener: sharpen_mesh(), SharpenStats
//   codec/lossless_codec.h      encode_lossless(), LosslessEncodeOptions and Stats,
//                               read_lossless_header(), and from codec/lossless_grid.h
//                               fit_lossless_grid(), LosslessGrid, kMaxQuantizationBits
//   codec/swingwrapper_codec.h  encode_swingwrapper(), SwingWrapperEncodeOptions and Stats,
//                               parse_swingwrapper_header()
//   codec/rate_control.h        rate control: encode_to_size(), encode_mesh_swingwrapper(),
//                               paper_edge_length(), first_edge_length(), auto_angle_bits()
//   codec/stream_decoder.h      StreamDecoder (decodes as the bytes arrive), decode_swg(),
//                               DecodeOptions and SharpenMode (sharpening on, off or as flagged)
//   retile/retiler.h            the retiler: Retiler (step(), snapshot() for observers),
//                               retile(), find_largest_length(), without_holes(),
//                               edge_length_for_triangles(), RetileOptions, RetileResult,
//                               RetileStep, RetileSnapshot, RetileFailure,
//                               measure_failure_thickness()
//   retile/length_prediction.h  predict_largest_length(): the largest L from thickness and size
//   metrics/surface_distance.h  measure_surface_distance(), SurfaceIndex, vertex_distances()
//   metrics/thickness.h         thickness_map(), thickness_at(), ThicknessOptions, kNoThickness
//   mixed/encode_request.h      EncodeRequest: one encoding as the CLI's options say it,
//                               check_encode_request(), swingwrapper_settings(), encode_request()
//   report/reports.h            the JSON of `info` and `measure`: file_info_json(),
//                               sizing_json(), distance_json() (nlohmann/json_fwd.hpp only)
//   compare/compare.h           the decimation + Draco baseline: baseline_at_budget(),
//                               swingwrapper_at_size(), decimate_quadric(), draco_encode()
//
// Link sww_core for all of it except compare/compare.h, whose functions are in sww_compare (the
// only library that links Draco and OpenMesh's tools). No OpenMesh or Draco header, nor any
// other template-heavy one, comes in through this header: the standard library and GLM's vec3.
#pragma once

#include "bitstream/container.h"
#include "codec/lossless_codec.h"
#include "codec/parts_codec.h"
#include "codec/rate_control.h"
#include "codec/stream_decoder.h"
#include "codec/swingwrapper_codec.h"
#include "common/file_io.h"
#include "common/status.h"
#include "compare/compare.h"
#include "edgebreaker/clers.h"
#include "geometry/denoise.h"
#include "geometry/dihedral.h"
#include "geometry/lift.h"
#include "mesh/indexed_mesh.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_measures.h"
#include "mesh/mesh_validate.h"
#include "metrics/surface_distance.h"
#include "metrics/thickness.h"
#include "mixed/encode_request.h"
#include "mixed/mixed_encoder.h"
#include "report/reports.h"
#include "retile/length_prediction.h"
#include "retile/retiler.h"
#include "sharpen/sharpen.h"
