#pragma once
/// \file
/// Umbrella header: every public step of cosk::core and the flow graph of cosk::graph.

#include <cosk/core/errors.h>
#include <cosk/core/types.h>

#include <cosk/io/read_mesh.h>
#include <cosk/io/skeleton_io.h>

#include <cosk/mesh/laplacian.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/mesh_info.h>
#include <cosk/mesh/points_inside_mesh.h>
#include <cosk/mesh/topology.h>
#include <cosk/mesh/validate_mesh.h>

#include <cosk/skeleton/collapse_to_graph.h>
#include <cosk/skeleton/extract_skeleton_mcf.h>
#include <cosk/skeleton/extract_skeleton_contraction.h>
#include <cosk/skeleton/feature_transform.h>
#include <cosk/skeleton/resample_skeleton.h>
#include <cosk/skeleton/skeleton_topology.h>
#include <cosk/skeleton/skeletonizer.h>

#include <cosk/synth/implicit.h>
#include <cosk/synth/polygonize.h>
#include <cosk/synth/shapes.h>
