#pragma once
/// \file
/// Umbrella header: every public step of cosk::core and the flow graph of cosk::graph.

#include <cosk/core/errors.h>
#include <cosk/core/types.h>

#include <cosk/io/segmentation_io.h>
#include <cosk/io/write_mesh.h>
#include <cosk/blend/blend_shapes.h>

#include <cosk/io/labels_io.h>
#include <cosk/io/read_mesh.h>
#include <cosk/io/skeleton_io.h>
#include <cosk/descriptors/compute_agd.h>
#include <cosk/descriptors/compute_geodesic_descriptors.h>
#include <cosk/descriptors/compute_geodesic_to_base.h>
#include <cosk/descriptors/compute_shape_context.h>
#include <cosk/descriptors/heat_geodesics.h>

#include <cosk/mesh/laplacian.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/mesh_info.h>
#include <cosk/mesh/points_inside_closed_mesh.h>
#include <cosk/mesh/points_inside_mesh.h>
#include <cosk/mesh/topology.h>
#include <cosk/mesh/validate_mesh.h>
#include <cosk/mesh/validate_mesh_mapped.h>

#include <cosk/skeleton/collapse_to_graph.h>
#include <cosk/skeleton/extract_skeleton_contraction.h>
#include <cosk/skeleton/extract_skeleton_mcf.h>
#include <cosk/skeleton/feature_transform.h>
#include <cosk/skeleton/keep_nodes_inside.h>
#include <cosk/skeleton/resample_skeleton.h>
#include <cosk/skeleton/skeleton_topology.h>
#include <cosk/skeleton/skeletonizer.h>

#include <cosk/descriptors/compute_conformal_factor.h>
#include <cosk/descriptors/compute_face_descriptors.h>
#include <cosk/descriptors/compute_sdf.h>
#include <cosk/descriptors/edge_histograms.h>
#include <cosk/descriptors/emd.h>
#include <cosk/descriptors/normalize_descriptor.h>

#include <cosk/family/aasc.h>
#include <cosk/family/cluster_family.h>
#include <cosk/family/compute_affinities.h>
#include <cosk/family/kmeans.h>

#include <cosk/prune/prune_semantic.h>
#include <cosk/prune/prune_skeleton.h>
#include <cosk/segment/alpha_expansion.h>
#include <cosk/segment/benchmark_metrics.h>
#include <cosk/segment/cosegment.h>
#include <cosk/segment/evaluate_segmentation.h>
#include <cosk/segment/match_labels.h>

#include <cosk/synth/implicit.h>
#include <cosk/synth/polygonize.h>
#include <cosk/synth/shapes.h>
#include <cosk/synth/synth_family.h>

#include <cosk/io/write_run_outputs.h>
#include <cosk/mesh/input_face_map.h>
#include <cosk/io/write_image.h>
#include <cosk/report/embedding_2d.h>
#include <cosk/report/palette.h>
#include <cosk/report/render_mesh.h>
#include <cosk/report/render_shape_images.h>
#include <cosk/report/write_report.h>

#include <cosk/pipeline/family_result.h>
#include <cosk/pipeline/pipeline_params.h>
#include <cosk/pipeline/pipeline_steps.h>
#include <cosk/pipeline/run_family_sequential.h>
#include <cosk/pipeline/shape_failure.h>

#include <cosk/graph/graph_options.h>
#include <cosk/graph/run_family_pipeline.h>
#include <cosk/graph/trace.h>
#include <cosk/graph/run_family_mpi.h>
