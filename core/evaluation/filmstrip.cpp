#include "core/evaluation/filmstrip.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "core/motion/resample.h"
#include "core/motion/rotation.h"

namespace motionstyle {
namespace {

constexpr double kCmPerPixel = 1.1;     // A 170 cm body is ~155 px tall.
constexpr double kViewWidthPx = 100;    // One view of one frame.
constexpr double kRowHeightPx = 190;
constexpr double kLabelWidthPx = 150;
constexpr double kTitleHeightPx = 28;
constexpr double kFloorPx = 180;        // Where y = 0 is drawn within a row.

std::string line_svg(double x1, double y1, double x2, double y2, const char* colour, double width) {
  char line[200];
  std::snprintf(line, sizeof line, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"%.1f\"/>\n",
                x1, y1, x2, y2, colour, width);
  return line;
}

std::string text_svg(double x, double y, const std::string& text, const char* attributes = "") {
  char head[120];
  std::snprintf(head, sizeof head, "<text x=\"%.1f\" y=\"%.1f\"%s>", x, y, attributes);
  return head + text + "</text>\n";
}

// Positions of frame f relative to the hips' ground point, in the body's facing frame
// (x left, y up, z forward).
std::vector<Vec3> local_pose(const ClipAnalysis& motion, int f) {
  const GlobalPoses& poses = motion.poses;
  const Quat to_local = conjugate(motion.root.rotation(f));
  std::vector<Vec3> out(poses.joints);
  for (int j = 0; j < poses.joints; ++j) out[j] = rotate(to_local, poses.position(f, j) - motion.root.positions[f]);
  return out;
}

void draw_view(std::ostringstream& svg, const ClipAnalysis& motion, const std::vector<Vec3>& pose, double centre_x,
               double floor_y, bool side) {
  const Skeleton& skeleton = *motion.clip.skeleton;
  // Side view: forward to the right. Front view: the body's left on the picture's right, as
  // when facing the viewer.
  const auto x_of = [&](const Vec3& p) { return centre_x + (side ? p.z : p.x) / kCmPerPixel; };
  const auto y_of = [&](const Vec3& p) { return floor_y - p.y / kCmPerPixel; };
  svg << line_svg(centre_x - 35, floor_y, centre_x + 35, floor_y, "#bbb", 1);
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const int parent = skeleton.joint(j).parent;
    if (parent < 0 || (parent == 0 && skeleton.joint(0).name == "joint_Root")) continue;  // The static scene root.
    const bool left = skeleton.joint(j).name.find("_L") != std::string::npos;
    svg << line_svg(x_of(pose[parent]), y_of(pose[parent]), x_of(pose[j]), y_of(pose[j]), left ? "#d0542c" : "#2c62d0", 2);
  }
}

}  // namespace

std::string filmstrip_svg(const std::string& title, const std::vector<FilmstripRow>& rows, int frames_across) {
  int frames = 1 << 30;
  for (const FilmstripRow& r : rows) frames = std::min(frames, r.motion->poses.frames);
  if (rows.empty() || frames <= 0) frames = 0;
  frames_across = std::max(1, frames_across);
  const double cell = 2 * kViewWidthPx + 10;
  const double width = kLabelWidthPx + frames_across * cell;
  const double height = kTitleHeightPx + rows.size() * kRowHeightPx;
  std::ostringstream svg;
  char head[200];
  std::snprintf(head, sizeof head,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" font-family=\"sans-serif\" "
                "font-size=\"12\">\n",
                width, height);
  svg << head << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << text_svg(8, 18, title + " (each frame: side view, forward to the right; front view; left limbs orange)",
                  " font-size=\"14\"");
  for (size_t r = 0; r < rows.size(); ++r) {
    const double top = kTitleHeightPx + r * kRowHeightPx;
    svg << text_svg(8, top + kRowHeightPx / 2, rows[r].label);
    for (int k = 0; k < frames_across && frames > 0; ++k) {
      const int f = frames_across == 1 ? frames / 2 : k * (frames - 1) / (frames_across - 1);
      const std::vector<Vec3> pose = local_pose(*rows[r].motion, f);
      const double left = kLabelWidthPx + k * cell;
      draw_view(svg, *rows[r].motion, pose, left + kViewWidthPx / 2, top + kFloorPx, true);
      draw_view(svg, *rows[r].motion, pose, left + 1.5 * kViewWidthPx, top + kFloorPx, false);
      if (r == 0) {
        char time[32];
        std::snprintf(time, sizeof time, "t = %.1f s", f * kModelFrameTime);
        svg << text_svg(left + kViewWidthPx - 25, top + 12, time, " fill=\"#666\"");
      }
    }
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace motionstyle
