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
// The arrow starts (a torque's axis) or ends (a force) above the hub, where
// neither the hub nor the props (0.03 m above the pivot) can hide it, and
// is never shorter than kArrowMinLengthM while a disturbance acts: a weak
// gust must still show.
constexpr double kArrowAboveHubM = 0.09;
constexpr double kArrowMinLengthM = 0.07;
constexpr double kArrowMaxLengthM = 0.24;  // at the trial's largest wrench
constexpr double kArrowWidthM = 0.012;
// The ghost is drawn 0.5 mm larger so it does not z-fight the body when
// tracking is perfect; no more, or its rim alone would look like an error.
constexpr double kGhostScale = 1.0;
constexpr double kGhostMarginM = 0.0005;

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
      context_(model, settings.width_px, settings.height_px) {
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
  const double length_m =
      kArrowMinLengthM +
      (kArrowMaxLengthM - kArrowMinLengthM) * magnitude / max_magnitude;
  const mjtNum* origin = data_->xpos + 3 * body_id_;
  const mjtNum anchor[3] = {origin[0], origin[1], origin[2] + kArrowAboveHubM};
  mjtNum from[3], to[3];
  for (int i = 0; i < 3; ++i) {
    const double step = length_m * vector[i] / magnitude;
    // A force pushes: the arrow points at the anchor. A torque's axis
    // starts there.
    from[i] = use_force ? anchor[i] - step : anchor[i];
    to[i] = use_force ? anchor[i] : anchor[i] + step;
  }
  mjvGeom* geom = AppendGeom(scene_.get());
  if (geom == nullptr) return;
  mjv_initGeom(geom, mjGEOM_ARROW, nullptr, nullptr, nullptr, kArrowRgba);
  mjv_makeConnector(geom, mjGEOM_ARROW, kArrowWidthM, from[0], from[1], from[2],
                    to[0], to[1], to[2]);
  MarkDecoration(geom);
}

namespace {

// mjr_overlay's margins around and between its two columns, about (4 of
// them at each side and between the columns, each about a character wide).
int OverlayMarginsPx(const mjrContext& context) {
  return 4 * TextWidthPx(context, mjFONT_NORMAL, "M");
}

}  // namespace

PaneLayout TrialRenderer::LayoutOfPane(int index, int count,
                                       bool disturbance) const {
  const int left = width_px_ * index / count;
  const int right = width_px_ * (index + 1) / count;
  return LayOutPane(mjrRect{left, 0, right - left, height_px_},
                    disturbance ? 2 : 1, *context_.context());
}

void TrialRenderer::DrawText(const TrialReplay::Sample& sample,
                             const TrialReplay& pane, double time_s,
                             const mjrRect& viewport,
                             const std::vector<int>& channels) {
  const mjrContext& context = *context_.context();
  // The error now is the error plot at its cursor; the numbers give the
  // running 2-norm, sqrt(sum of e^2 over the samples so far), each row cut
  // to what the pane holds (measured in the font's own widths).
  std::string names = "scenario\nlaw\ntrial, t";
  for (int c : channels) {
    names += fmt::format("\n{} ||e||_2 so far", kChannelNames[c]);
  }
  const bool disturbed = pane.max_force_n() > 0 || pane.max_torque_nm() > 0;
  if (disturbed) names += "\ndisturbance";
  int names_px = 0;
  for (std::size_t start = 0; start <= names.size();) {
    const std::size_t end = std::min(names.find('\n', start), names.size());
    names_px = std::max(
        names_px,
        TextWidthPx(context, mjFONT_NORMAL, names.substr(start, end - start)));
    start = end + 1;
  }
  const int value_px =
      std::max(0, viewport.width - names_px - OverlayMarginsPx(context));
  auto fit = [&](const std::string& text) {
    return FitToWidth(context, mjFONT_NORMAL, text, value_px);
  };
  std::string values =
      fit(labels_.scenario) + "\n" + fit(labels_.law) + "\n" +
      fit(fmt::format("{} of {}, {:.2f} s", pane.record().trial,
                      labels_.trials_total, time_s));
  for (int c : channels) {
    values +=
        "\n" + fit(fmt::format("{:.3g} rad", sample.error_2norm_so_far[c]));
  }
  if (disturbed) {
    const double force = mju_norm3(sample.wrench.data());
    const double torque = mju_norm3(sample.wrench.data() + 3);
    values +=
        "\n" + fit(pane.max_force_n() > 0 ? fmt::format("{:.3g} N", force)
                                          : fmt::format("{:.3g} N m", torque));
  }
  // Which trial the pane is, before or after learning, large at the top;
  // the numbers under it.
  const int title_px = viewport.width - OverlayMarginsPx(context) / 2;
  mjr_overlay(mjFONT_BIG, mjGRID_TOPLEFT, viewport,
              PaneTitle(context, pane.record().trial, title_px).c_str(),
              nullptr, &context);
  const int title_height = TextRowPx(context, mjFONT_BIG) + 8;
  const mjrRect below_title{viewport.left, viewport.bottom, viewport.width,
                            std::max(0, viewport.height - title_height)};
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, below_title, names.c_str(),
              values.c_str(), &context);
}

void TrialRenderer::DrawLegend(const mjrRect& legend, ArrowKind arrow) {
  // What the colours mean: nothing in the model is magenta or orange. Each
  // row is a swatch of the colour with its name, then what it shows.
  const mjrContext& context = *context_.context();
  struct Row {
    const float* rgba;
    const char* swatch;
    const char* meaning;
  };
  const Row rows[] = {{kGhostRgba, "ghost", "reference attitude r(t)"},
                      {kArrowRgba, "arrow",
                       arrow == ArrowKind::kForce ? "disturbance force"
                                                  : "disturbance torque axis"}};
  const int count = arrow == ArrowKind::kNone ? 1 : 2;
  const int row_height = legend.height / count;
  const int pad = TextWidthPx(context, mjFONT_NORMAL, "M");
  for (int i = 0; i < count; ++i) {
    const Row& row = rows[i];
    const int bottom = legend.bottom + legend.height - (i + 1) * row_height;
    const int swatch_width =
        TextWidthPx(context, mjFONT_NORMAL, row.swatch) + 2 * pad;
    const int meaning_width =
        std::min(legend.width - swatch_width,
                 TextWidthPx(context, mjFONT_NORMAL, row.meaning) + 2 * pad);
    // The swatch at full strength: the ghost's own alpha would mix it with
    // whatever is behind the legend.
    mjr_label(mjrRect{legend.left, bottom, swatch_width, row_height - 2},
              mjFONT_NORMAL, row.swatch, row.rgba[0], row.rgba[1], row.rgba[2],
              1.0f, 0.05f, 0.05f, 0.05f, &context);
    mjr_label(mjrRect{legend.left + swatch_width, bottom,
                      std::max(0, meaning_width), row_height - 2},
              mjFONT_NORMAL, row.meaning, 0.1f, 0.1f, 0.1f, 0.6f, 1.0f, 1.0f,
              1.0f, &context);
  }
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

  const bool disturbed = pane.max_force_n() > 0 || pane.max_torque_nm() > 0;
  const PaneLayout layout =
      LayOutPane(viewport, disturbed ? 2 : 1, *context_.context());
  if (content.plot) {
    plots_.Draw(pane.record(), sample.sample_index, time_s, layout, channels,
                range_rad, content.cursor, context_.context());
  }
  if (content.overlay) {
    DrawLegend(layout.legend, !disturbed               ? ArrowKind::kNone
                              : pane.max_force_n() > 0 ? ArrowKind::kForce
                                                       : ArrowKind::kTorque);
    DrawText(sample, pane, time_s, viewport, channels);
  }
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
