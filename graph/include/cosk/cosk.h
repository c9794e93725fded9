#pragma once
/// \file
/// Umbrella header: every public step of cosk::core and the flow graph of cosk::graph.

#include <cosk/core/errors.h>
#include <cosk/core/types.h>

#include <cosk/mesh/laplacian.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/topology.h>

#include <cosk/family/aasc.h>
#include <cosk/family/cluster_family.h>
#include <cosk/family/compute_affinities.h>
#include <cosk/family/kmeans.h>

#include <cosk/prune/prune_semantic.h>
#include <cosk/prune/prune_skeleton.h>

#include <cosk/synth/implicit.h>
#include <cosk/synth/polygonize.h>
#include <cosk/synth/shapes.h>
