#include "client/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace motionstyle {
namespace {

constexpr double kWidth = 960, kLeft = 70, kRight = 20;
constexpr double kPanelHeight = 150, kBarsHeight = 50, kTop = 40, kGap = 28;
constexpr const char* kLeftColour = "#f28e2b";   // Orange: left foot, as in the paper.
constexpr const char* kRightColour = "#4e9fd8";  // Light blue: right foot.

std::string fmt(const char* format, double a = 0, double b = 0, double c = 0, double d = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, a, b, c, d);
  return buffer;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// Frame ranges [begin, end) where `foot` touches the ground.
std::vector<std::pair<int, int>> contact_runs(const ContactLabels& contacts, int foot) {
  std::vector<std::pair<int, int>> runs;
  for (int f = 0; f < static_cast<int>(contacts.size());) {
    if (!contacts[f][foot]) { ++f; continue; }
    const int begin = f;
    while (f < static_cast<int>(contacts.size()) && contacts[f][foot]) ++f;
    runs.emplace_back(begin, f);
  }
  return runs;
}

class Panel {
 public:
  Panel(double top, int frames) : top_(top), frames_(std::max(frames, 2)) {}
  double x(double frame) const { return kLeft + (kWidth - kLeft - kRight) * frame / (frames_ - 1); }
  double top() const { return top_; }

 private:
  double top_;
  int frames_;
};

std::string curve_panel(const Panel& panel, const std::vector<double>& values,
                        const std::string& label, const HipContactPlot& plot, bool shade) {
  double lo = 0, hi = 0;
  for (double v : values) { lo = std::min(lo, v); hi = std::max(hi, v); }
  if (hi - lo < 1e-6) { hi += 1; lo -= 1; }
  const double pad = 0.08 * (hi - lo);
  lo -= pad;
  hi += pad;
  const auto y = [&](double v) { return panel.top() + kPanelHeight * (hi - v) / (hi - lo); };
  std::string svg;
  if (shade) {
    for (int foot = 0; foot < 2; ++foot) {
      for (auto [b, e] : contact_runs(plot.contacts, foot)) {
        svg += fmt("<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' ", panel.x(b), panel.top(),
                   std::max(1.0, panel.x(e - 1) - panel.x(b)), kPanelHeight);
        svg += std::string("fill='") + (foot == 0 ? kLeftColour : kRightColour) +
               "' fill-opacity='0.18'/>\n";
      }
    }
  }
  svg += fmt("<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='none' stroke='#999'/>\n",
             kLeft, panel.top(), kWidth - kLeft - kRight, kPanelHeight);
  if (lo < 0 && hi > 0) {
    svg += fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#bbb' stroke-dasharray='4 3'/>\n",
               kLeft, y(0), kWidth - kRight, y(0));
  }
  svg += "<polyline fill='none' stroke='#222' stroke-width='1.5' points='";
  for (size_t f = 0; f < values.size(); ++f) svg += fmt("%.1f,%.1f ", panel.x(f), y(values[f]));
  svg += "'/>\n";
  svg += fmt("<text x='%.1f' y='%.1f' font-size='12' text-anchor='end'>%.0f</text>\n", kLeft - 6,
             y(hi) + 10, hi);
  svg += fmt("<text x='%.1f' y='%.1f' font-size='12' text-anchor='end'>%.0f</text>\n", kLeft - 6,
             y(lo), lo);
  svg += fmt("<text x='%.1f' y='%.1f' font-size='13'>", kLeft + 6, panel.top() + 15) +
         escape(label) + "</text>\n";
  return svg;
}

}  // namespace

std::string render_hip_contact_svg(const HipContactPlot& plot) {
  const int frames = plot.hip.frames();
  const double fps = 1.0 / plot.frame_time;
  std::vector<double> forward(frames), left(frames);
  for (int f = 0; f < frames; ++f) {
    forward[f] = plot.hip.velocity[f].z * fps;
    left[f] = plot.hip.velocity[f].x * fps;
  }
  const double height = kTop + 2 * kPanelHeight + kBarsHeight + 2 * kGap + 40;
  std::string svg = fmt("<svg xmlns='http://www.w3.org/2000/svg' width='%.0f' height='%.0f' "
                        "font-family='sans-serif'>\n", kWidth, height);
  svg += "<rect width='100%' height='100%' fill='white'/>\n";
  svg += "<text x='" + fmt("%.0f", kLeft) + "' y='24' font-size='15'>" + escape(plot.title) +
         "</text>\n";

  const Panel top(kTop, frames);
  svg += curve_panel(top, forward, "hip velocity z (forward), cm/s", plot, false);

  const double bars_top = kTop + kPanelHeight + kGap;
  const Panel bars(bars_top, frames);
  for (int foot = 0; foot < 2; ++foot) {
    const double row = bars_top + foot * (kBarsHeight / 2);
    svg += fmt("<text x='%.1f' y='%.1f' font-size='12' text-anchor='end'>", kLeft - 6,
               row + kBarsHeight / 4 + 4) + (foot == 0 ? "left" : "right") + "</text>\n";
    for (auto [b, e] : contact_runs(plot.contacts, foot)) {
      svg += fmt("<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' ", bars.x(b), row + 3,
                 std::max(1.0, bars.x(e - 1) - bars.x(b)), kBarsHeight / 2 - 6);
      svg += std::string("fill='") + (foot == 0 ? kLeftColour : kRightColour) + "'/>\n";
    }
  }

  const Panel bottom(bars_top + kBarsHeight + kGap, frames);
  svg += curve_panel(bottom, left, "hip velocity x (left), cm/s; shaded: contact (orange left, blue right)",
                     plot, true);

  // Time axis in seconds.
  const double axis_y = bottom.top() + kPanelHeight + 16;
  const double duration = (frames - 1) * plot.frame_time;
  const double step = duration > 20 ? 5 : duration > 8 ? 2 : duration > 3 ? 1 : 0.5;
  for (double t = 0; t <= duration + 1e-9; t += step) {
    svg += fmt("<text x='%.1f' y='%.1f' font-size='11' text-anchor='middle'>%.1f</text>\n",
               bottom.x(t / plot.frame_time), axis_y, t);
  }
  svg += fmt("<text x='%.1f' y='%.1f' font-size='12' text-anchor='middle'>time (s)</text>\n",
             (kWidth + kLeft) / 2, axis_y + 18);
  svg += "</svg>\n";
  return svg;
}

}  // namespace motionstyle
