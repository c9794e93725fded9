#pragma once
/// \file
/// Umbrella header: every public step of cosk::core and the flow graph of cosk::graph.

#include <cosk/core/errors.h>
#include <cosk/core/types.h>

#include <cosk/blend/blend_shapes.h>

#include <cosk/io/labels_io.h>
#include <cosk/io/read_mesh.h>

#include <cosk/mesh/laplacian.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/mesh_info.h>
#include <cosk/mesh/topology.h>
#include <cosk/mesh/validate_mesh.h>

#include <cosk/segment/alpha_expansion.h>
#include <cosk/segment/benchmark_metrics.h>
#include <cosk/segment/cosegment.h>
#include <cosk/segment/evaluate_segmentation.h>
#include <cosk/segment/match_labels.h>

#include <cosk/synth/implicit.h>
#include <cosk/synth/polygonize.h>
#include <cosk/synth/shapes.h>
