#pragma once
/// \file
/// Umbrella header: every public step of cosk::core and the flow graph of cosk::graph.

#include <cosk/core/errors.h>
#include <cosk/core/types.h>

#include <cosk/io/read_mesh.h>

#include <cosk/mesh/laplacian.h>
#include <cosk/mesh/measures.h>
#include <cosk/mesh/mesh_info.h>
#include <cosk/mesh/topology.h>
#include <cosk/mesh/validate_mesh.h>
#include <cosk/mesh/validate_mesh_mapped.h>

#include <cosk/synth/implicit.h>
#include <cosk/synth/polygonize.h>
#include <cosk/synth/shapes.h>
