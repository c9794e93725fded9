#pragma once
/// \file
/// The run report: ONE self-contained HTML file (no network, no scripts, no external fonts;
/// inline CSS, inline SVG plots, PNG data URIs for the renders) that opens in any browser.
///
/// Family: summary, the 2-D embedding of all skeleton edges coloured by cluster (paper Fig. 5),
/// the five alpha weights (bar chart), per-stage timings, failures, accuracy when given.
/// Per shape: the mesh coloured by co-segmentation label with the initial skeleton and, beside
/// it, the labelled co-skeleton (paper Figs. 2 and 9) from each rendered view (default: the best
/// axis view and a three-quarter view); node/edge counts.

#include <cosk/pipeline/family_result.h>
#include <cosk/pipeline/pipeline_params.h>
#include <cosk/report/embedding_2d.h>
#include <cosk/report/render_shape_images.h>

#include <filesystem>
#include <map>
#include <string>

namespace cosk {

struct ReportParams {
  std::string title = "cosk co-skeleton report";  ///< page title and heading
  std::map<std::string, double> accuracy{};  ///< per-shape accuracy in [0, 1] by name (truth
                                           ///< given); empty: no accuracy section
  double family_accuracy = -1.0;           ///< family accuracy in [0, 1]; < 0: not shown
  Embedding2dParams embedding{};           ///< the 2-D embedding of the spectral rows
  ShapeImageParams images{};               ///< renders of shapes that still hold their mesh and
                                           ///< have no entry in `images`
};

/// The report's HTML. A shape's pictures come from `images` (by name) or, when absent there,
/// are rendered from its mesh when the result kept it; otherwise the shape shows its counts only.
/// \throws InvalidInput when an accuracy is not in [0, 1]; errors of `embedding_2d`.
std::string report_html(const FamilyResult& result, const std::map<std::string, ShapeImages>& images,
                        const PipelineParams& pipeline, const ReportParams& params = {});

/// Writes `report_html(...)` to `path`. \throws as `report_html`; IoError naming the file.
void write_report(const std::filesystem::path& path, const FamilyResult& result,
                  const std::map<std::string, ShapeImages>& images, const PipelineParams& pipeline,
                  const ReportParams& params = {});

}  // namespace cosk
