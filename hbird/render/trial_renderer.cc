#include "hbird/render/trial_renderer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "hbird/base/channels.h"
#include "hbird/plant/attitude.h"
#include "hbird/plant/model_names.h"
#include "hbird/render/plot_lines.h"

namespace hbird {
namespace {

constexpr int kMaxSceneGeoms = 500;
// Magenta: no material of the model is near it (the props are blue and
// green), so the ghost reads as the reference, not as a part of the body.
constexpr float kGhostRgba[4] = {1.0f, 0.15f, 0.85f, 0.4f};
constexpr float kArrowRgba[4] = {1.0f, 0.55f, 0.05f, 1.0f};
constexpr double kArrowMaxLengthM = 0.35;  // at the trial's largest wrench
constexpr double kArrowWidthM = 0.012;
// The ghost is drawn 0.5 mm larger so it does not z-fight the body when
// tracking is perfect; no more, or its rim alone would look like an error.
constexpr double kGhostScale = 1.0;
constexpr double kGhostMarginM = 0.0005;
constexpr int kFontCharPx = 8;      // mjFONT_NORMAL at font scale 100, about
constexpr int kTitleHeightPx = 34;  // a line of mjFONT_BIG and its margin

std::string CameraNames(const mjModel* m) {
  std::string names;
  for (int i = 0; i < m->ncam; ++i) {
    names += fmt::format("{}{}", names.empty() ? "" : ", ",
                         mj_id2name(m, mjOBJ_CAMERA, i));
  }
  return names.empty() ? "free" : names + ", free";
}

mjvGeom* AppendGeom(mjvScene* scene) {
  if (scene->ngeom >= scene->maxgeom) return nullptr;
  return scene->geoms + scene->ngeom++;
}

// Decorations own no model object (MuJoCo 2.2.2 leaves these unset).
void MarkDecoration(mjvGeom* geom) {
  geom->objtype = mjOBJ_UNKNOWN;
  geom->objid = -1;
  geom->category = mjCAT_DECOR;
  geom->segid = -1;
}

}  // namespace

int FrameCount(double duration_s, int fps) {
  return std::max(1, static_cast<int>(std::lround(duration_s * fps)));
}

// --- TrialReplay -------------------------------------------------------------

TrialReplay::TrialReplay(const TrialRecord& record) : record_(record) {
  const Eigen::Index samples = record.time_s.size();
  if (samples == 0 || record.qpos.rows() != samples || record.qpos.cols() < 4) {
    throw RenderError(fmt::format(
        "trial {}: no recorded qpos to replay ({} samples, qpos {}x{})",
        record.trial, samples, record.qpos.rows(), record.qpos.cols()));
  }
  const Eigen::MatrixXd error = record.reference_rad - record.output_rad;
  cumulative_error_sq_.resize(samples, 3);
  Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
  for (Eigen::Index n = 0; n < samples; ++n) {
    sum += error.row(n).cwiseAbs2();
    cumulative_error_sq_.row(n) = sum;
  }
  if (record.disturbance_wrench.rows() == samples) {
    max_force_n_ =
        record.disturbance_wrench.leftCols(3).rowwise().norm().maxCoeff();
    max_torque_nm_ =
        record.disturbance_wrench.rightCols(3).rowwise().norm().maxCoeff();
  }
}

TrialReplay::Sample TrialReplay::At(double time_s) const {
  const Eigen::VectorXd& t = record_.time_s;
  const Eigen::Index last = t.size() - 1;
  // Samples are uniform, but search anyway: the CSV is the truth.
  Eigen::Index n =
      static_cast<Eigen::Index>(
          std::upper_bound(t.data(), t.data() + t.size(), time_s) - t.data()) -
      1;
  n = std::clamp<Eigen::Index>(n, 0, last);
  const Eigen::Index next = std::min(n + 1, last);
  const double span = t(next) - t(n);
  const double fraction =
      span > 0 ? std::clamp((time_s - t(n)) / span, 0.0, 1.0) : 0.0;

  Sample s;
  s.sample_index = static_cast<std::size_t>(n);
  const Eigen::Index nq = record_.qpos.cols();
  s.qpos.resize(nq);
  for (Eigen::Index j = 0; j < nq; ++j) {
    s.qpos[j] =
        (1 - fraction) * record_.qpos(n, j) + fraction * record_.qpos(next, j);
  }
  // Ball joint quaternion (the first four entries): same hemisphere, then
  // normalised (nlerp).
  double dot = 0.0;
  for (int j = 0; j < 4; ++j) dot += record_.qpos(n, j) * record_.qpos(next, j);
  if (dot < 0) {
    for (int j = 0; j < 4; ++j) {
      s.qpos[j] = (1 - fraction) * record_.qpos(n, j) -
                  fraction * record_.qpos(next, j);
    }
  }
  mju_normalize4(s.qpos.data());
  for (int c = 0; c < 3; ++c) {
    s.reference_rad[c] = (1 - fraction) * record_.reference_rad(n, c) +
                         fraction * record_.reference_rad(next, c);
    s.output_rad[c] = (1 - fraction) * record_.output_rad(n, c) +
                      fraction * record_.output_rad(next, c);
    s.error_rad[c] = s.reference_rad[c] - s.output_rad[c];
    s.error_2norm_so_far[c] = std::sqrt(cumulative_error_sq_(n, c));
  }
  for (int c = 0; c < 6; ++c) {
    s.wrench[c] = record_.disturbance_wrench.rows() == t.size()
                      ? record_.disturbance_wrench(n, c)
                      : 0.0;
  }
  return s;
}

// --- TrialRenderer
// -------------------------------------------------------------

void TrialRenderer::SceneDeleter::operator()(mjvScene* scene) const {
  mjv_freeScene(scene);
  delete scene;
}

TrialRenderer::TrialRenderer(const mjModel* model,
                             const RenderSettings& settings, VideoLabels labels)
    : model_(model),
      settings_(settings),
      labels_(std::move(labels)),
      width_px_(settings.width_px),
      height_px_(settings.height_px),
      data_(MakeData(model)),
      ghost_data_(MakeData(model)),
      context_(model, settings.width_px, settings.height_px),
      figure_(std::make_unique<mjvFigure>()) {
  body_id_ = mj_name2id(model, mjOBJ_BODY, model_names::kBody);
  const int joint = mj_name2id(model, mjOBJ_JOINT, model_names::kBallJoint);
  if (body_id_ < 0 || joint < 0 || model->jnt_type[joint] != mjJNT_BALL) {
    throw RenderError(
        fmt::format("model has no body '{}' on a ball joint '{}' to render",
                    model_names::kBody, model_names::kBallJoint));
  }
  ball_qpos_address_ = model->jnt_qposadr[joint];
  for (int g = 0; g < model->ngeom; ++g) {
    if (model->geom_bodyid[g] == body_id_) body_geoms_.push_back(g);
  }

  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  if (settings.camera == "free") {
    mjv_defaultFreeCamera(model, &camera_);
  } else {
    const int id = mj_name2id(model, mjOBJ_CAMERA, settings.camera.c_str());
    if (id < 0) {
      throw RenderError(
          fmt::format("render.camera: no camera '{}' in the "
                      "model (cameras: {})",
                      settings.camera, CameraNames(model)));
    }
    camera_.type = mjCAMERA_FIXED;
    camera_.fixedcamid = id;
  }
  scene_.reset(new mjvScene);
  mjv_defaultScene(scene_.get());
  mjv_makeScene(model, scene_.get(), kMaxSceneGeoms);
  scene_->flags[mjRND_SHADOW] = settings.shadows;
  scene_->flags[mjRND_REFLECTION] = settings.reflections;
}

TrialRenderer::~TrialRenderer() = default;

void TrialRenderer::RemoveBody() {
  mjvScene& scene = *scene_;
  int kept = 0;
  for (int i = 0; i < scene.ngeom; ++i) {
    const mjvGeom& geom = scene.geoms[i];
    const bool body_geom = geom.objtype == mjOBJ_GEOM && geom.objid >= 0 &&
                           model_->geom_bodyid[geom.objid] == body_id_;
    if (!body_geom) scene.geoms[kept++] = geom;
  }
  scene.ngeom = kept;
}

void TrialRenderer::AddGhost(const TrialReplay::Sample& sample) {
  mjtNum* qpos = ghost_data_->qpos + ball_qpos_address_;
  EulerZyxToWxyz(
      Eigen::Vector3d(sample.reference_rad[0], sample.reference_rad[1],
                      sample.reference_rad[2]),
      qpos);
  mj_kinematics(model_, ghost_data_.get());
  for (int g : body_geoms_) {
    mjvGeom* geom = AppendGeom(scene_.get());
    if (geom == nullptr) return;
    mjtNum size[3];
    for (int i = 0; i < 3; ++i) {
      size[i] = kGhostScale * model_->geom_size[3 * g + i] + kGhostMarginM;
    }
    mjv_initGeom(geom, model_->geom_type[g], size,
                 ghost_data_->geom_xpos + 3 * g, ghost_data_->geom_xmat + 9 * g,
                 kGhostRgba);
    MarkDecoration(geom);
  }
}

void TrialRenderer::AddDisturbanceArrow(const TrialReplay& pane,
                                        const TrialReplay::Sample& sample) {
  // The force if there is one, else the torque (about its axis).
  const bool use_force = pane.max_force_n() > 0;
  const double max_magnitude =
      use_force ? pane.max_force_n() : pane.max_torque_nm();
  if (!(max_magnitude > 0)) return;
  const double* vector = sample.wrench.data() + (use_force ? 0 : 3);
  const double magnitude = mju_norm3(vector);
  if (magnitude <= 1e-9 * max_magnitude) return;  // hidden when zero
  const double length_m = kArrowMaxLengthM * magnitude / max_magnitude;
  const mjtNum* com = data_->xipos + 3 * body_id_;
  mjtNum from[3], to[3];
  for (int i = 0; i < 3; ++i) {
    const double step = length_m * vector[i] / magnitude;
    // A force pushes on the body: the arrow ends there. A torque's axis
    // starts there.
    from[i] = use_force ? com[i] - step : com[i];
    to[i] = use_force ? com[i] : com[i] + step;
  }
  mjvGeom* geom = AppendGeom(scene_.get());
  if (geom == nullptr) return;
  mjv_initGeom(geom, mjGEOM_ARROW, nullptr, nullptr, nullptr, kArrowRgba);
  mjv_makeConnector(geom, mjGEOM_ARROW, kArrowWidthM, from[0], from[1], from[2],
                    to[0], to[1], to[2]);
  MarkDecoration(geom);
}

void TrialRenderer::DrawPlot(const TrialReplay& pane, std::size_t last_sample,
                             const mjrRect& viewport,
                             const std::vector<int>& channels,
                             const std::array<double, 2>& range_rad) {
  mjvFigure& f = *figure_;
  mjv_defaultFigure(&f);
  std::snprintf(f.title, sizeof f.title, "attitude (rad)");
  std::snprintf(f.xlabel, sizeof f.xlabel, "t (s)");
  std::snprintf(f.xformat, sizeof f.xformat, "%%.0f");
  std::snprintf(f.yformat, sizeof f.yformat, "%%.2f");
  // mjr_figure's own legend shows only the rows that fit inside its axes
  // (one or two in a small plot): the legend is a column of labels beside
  // the axes instead, one per line.
  f.flg_legend = 0;
  f.flg_extend = 0;
  f.figurergba[3] = 0.6f;
  f.linewidth = 2.0f;
  f.gridsize[0] = 6;
  f.gridsize[1] = viewport.height >= 200 ? 5 : 3;  // labels must not overlap
  const TrialRecord& r = pane.record();
  const double margin = 0.1 * std::max(range_rad[1] - range_rad[0], 1e-3);
  f.range[0][0] = static_cast<float>(r.time_s(0));
  f.range[0][1] = static_cast<float>(r.time_s(r.time_s.size() - 1));
  f.range[1][0] = static_cast<float>(range_rad[0] - margin);
  f.range[1][1] = static_cast<float>(range_rad[1] + margin);
  const std::vector<PlotLine> lines = PlotLinesFor(channels);
  const std::size_t samples = static_cast<std::size_t>(r.time_s.size());
  // mjvFigure has one line width and no dash pattern: references are told
  // apart from responses by a pale shade of the channel's colour.
  const std::size_t stride = (samples + mjMAXLINEPNT - 1) / mjMAXLINEPNT;
  const int count = std::min<int>(static_cast<int>(lines.size()), mjMAXLINE);
  for (int i = 0; i < count; ++i) {
    const PlotLine& line = lines[i];
    const Eigen::MatrixXd& source =
        line.reference ? r.reference_rad : r.output_rad;
    std::snprintf(f.linename[i], sizeof f.linename[i], "%s",
                  line.legend.c_str());
    std::memcpy(f.linergb[i], line.rgb.data(), sizeof f.linergb[i]);
    // References are known in advance: drawn whole. Outputs grow with time.
    const std::size_t end = line.reference ? samples : last_sample + 1;
    int points = 0;
    for (std::size_t n = 0; n < end && points < mjMAXLINEPNT; n += stride) {
      f.linedata[i][2 * points] = static_cast<float>(r.time_s(n));
      f.linedata[i][2 * points + 1] =
          static_cast<float>(source(n, line.channel));
      ++points;
    }
    f.linepnt[i] = points;
  }
  const int legend_width = viewport.width * 22 / 100;
  const mjrRect axes{viewport.left, viewport.bottom,
                     viewport.width - legend_width, viewport.height};
  mjr_figure(axes, &f, context_.context());
  if (count == 0) return;
  const int row_height =
      std::min(viewport.height / count, viewport.height / 6 * 3 / 2);
  for (int i = 0; i < count; ++i) {
    const mjrRect row{axes.left + axes.width,
                      viewport.bottom + viewport.height - (i + 1) * row_height,
                      legend_width, row_height};
    mjr_label(row, mjFONT_NORMAL, lines[i].legend.c_str(), 0.1f, 0.1f, 0.1f,
              0.6f, lines[i].rgb[0], lines[i].rgb[1], lines[i].rgb[2],
              context_.context());
  }
}

namespace {

// "trial 1 (before learning)", "trial 16 (after learning)".
std::string PaneTitle(int trial) {
  return trial == 1 ? std::string("trial 1 (before learning)")
                    : fmt::format("trial {} (after learning)", trial);
}

std::string FitText(const std::string& text, std::size_t max_chars) {
  if (text.size() <= max_chars) return text;
  std::size_t cut = max_chars > 3 ? max_chars - 3 : 0;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) {
    --cut;  // not inside a UTF-8 sequence
  }
  return text.substr(0, cut) + "...";
}

}  // namespace

void TrialRenderer::DrawText(const TrialReplay::Sample& sample,
                             const TrialReplay& pane, double time_s,
                             const mjrRect& viewport,
                             const std::vector<int>& channels) {
  // The running 2-norm is sqrt(sum of e^2 over the samples so far), not the
  // error now: both are shown, each named for what it is, one per row so
  // a row fits a half-width pane (320 px of a 640 px side-by-side frame;
  // MuJoCo's normal font is about 8 px a character): the names column is
  // at most 20 characters, the values are cut to what is left.
  const std::size_t value_chars = static_cast<std::size_t>(
      std::max(8, (viewport.width - 20 * kFontCharPx - 24) / kFontCharPx));
  std::string names = "scenario\nlaw\ntrial, t";
  std::string values = fmt::format(
      "{}\n{}\n{} of {}, {:.2f} s", FitText(labels_.scenario, value_chars),
      FitText(labels_.law, value_chars), pane.record().trial,
      labels_.trials_total, time_s);
  for (int c : channels) {
    names += fmt::format("\n{} e(t)\n{} ||e||_2 so far", kChannelNames[c],
                         kChannelNames[c]);
    values += fmt::format("\n{:+.3f} rad\n{:.3g} rad", sample.error_rad[c],
                          sample.error_2norm_so_far[c]);
  }
  const double force = mju_norm3(sample.wrench.data());
  const double torque = mju_norm3(sample.wrench.data() + 3);
  if (pane.max_force_n() > 0 || pane.max_torque_nm() > 0) {
    names += "\ndisturbance";
    values += force > 0 ? fmt::format("\n{:.3g} N", force)
                        : fmt::format("\n{:.3g} N m", torque);
  }
  // Which trial the pane is, before or after learning, large at the top;
  // the numbers under it.
  mjr_overlay(mjFONT_BIG, mjGRID_TOPLEFT, viewport,
              PaneTitle(pane.record().trial).c_str(), nullptr,
              context_.context());
  const mjrRect below_title{viewport.left, viewport.bottom, viewport.width,
                            std::max(0, viewport.height - kTitleHeightPx)};
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, below_title, names.c_str(),
              values.c_str(), context_.context());
}

void TrialRenderer::DrawLegend(const mjrRect& above_plot) {
  // What the colours mean: nothing in the model is magenta or orange.
  mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, above_plot,
              "magenta ghost\norange arrow",
              "reference attitude r(t)\ndisturbance force", context_.context());
}

void TrialRenderer::RenderPane(const TrialReplay& pane,
                               const TrialReplay::Sample& sample, double time_s,
                               const mjrRect& viewport,
                               const std::vector<int>& channels,
                               const std::array<double, 2>& range_rad,
                               const FrameContent& content) {
  mju_copy(data_->qpos, sample.qpos.data(),
           std::min<int>(model_->nq, static_cast<int>(sample.qpos.size())));
  mj_kinematics(model_, data_.get());
  mj_camlight(model_, data_.get());
  mjv_updateScene(model_, data_.get(), &option_, nullptr, &camera_, mjCAT_ALL,
                  scene_.get());
  if (!content.body) RemoveBody();
  if (content.ghost) AddGhost(sample);
  if (content.disturbance) AddDisturbanceArrow(pane, sample);
  mjr_render(viewport, scene_.get(), context_.context());

  if (content.plot) {
    // Wide panes: the plot in the lower right; tall ones: along the bottom.
    // Small enough to leave the vehicle (framed by the camera above the
    // plot's corner) in view.
    const bool wide = 5 * viewport.width >= 6 * viewport.height;
    const int plot_width =
        wide ? viewport.width * 36 / 100 : viewport.width * 96 / 100;
    const int plot_height = viewport.height * (wide ? 32 : 26) / 100;
    const mjrRect plot{
        viewport.left + viewport.width - plot_width - viewport.width * 2 / 100,
        viewport.bottom + viewport.height * 2 / 100, plot_width, plot_height};
    DrawPlot(pane, sample.sample_index, plot, channels, range_rad);
    if (content.overlay) {
      // Beside the plot in a wide pane, above it in a tall one.
      DrawLegend(wide ? mjrRect{viewport.left, viewport.bottom,
                                viewport.width - plot_width, viewport.height}
                      : mjrRect{viewport.left, plot.bottom + plot_height + 4,
                                viewport.width, viewport.height - plot_height});
    }
  }
  if (content.overlay) DrawText(sample, pane, time_s, viewport, channels);
}

void TrialRenderer::RenderFrame(std::span<const TrialReplay* const> panes,
                                double time_s, const FrameContent& content,
                                std::vector<std::uint8_t>* rgb) {
  if (panes.empty() || panes.size() > 2) {
    throw RenderError(
        fmt::format("a frame shows 1 or 2 trials, got {}", panes.size()));
  }
  context_.MakeCurrent();
  // One legend and one y range for every pane, so before and after compare
  // by eye.
  std::vector<const TrialRecord*> records;
  for (const TrialReplay* pane : panes) records.push_back(&pane->record());
  const std::vector<int> channels = PlottedChannels(records);
  std::array<double, 2> range = PlotRangeRad(*records[0], channels);
  for (const TrialRecord* record : records) {
    const std::array<double, 2> pane_range = PlotRangeRad(*record, channels);
    range[0] = std::min(range[0], pane_range[0]);
    range[1] = std::max(range[1], pane_range[1]);
  }
  const int count = static_cast<int>(panes.size());
  for (int i = 0; i < count; ++i) {
    const int left = width_px_ * i / count;
    const int right = width_px_ * (i + 1) / count;
    const mjrRect viewport{left, 0, right - left, height_px_};
    RenderPane(*panes[i], panes[i]->At(time_s), time_s, viewport, channels,
               range, content);
  }
  rgb->resize(static_cast<std::size_t>(width_px_) * height_px_ * 3);
  context_.ReadPixels(rgb->data());
}

}  // namespace hbird
