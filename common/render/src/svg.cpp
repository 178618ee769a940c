#include "lagat/render/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "lagat/util/error.hpp"

namespace lagat {

namespace {

constexpr double kHeader = 1.6;  // units above the map: title, step counter, legend

std::string escape_xml(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// HSL (s = 0.65, l = 0.5) to "#rrggbb"; and whether black text reads better on it.
std::string hsl_hex(double hue) {
  const double s = 0.65, l = 0.5;
  const double c = (1 - std::fabs(2 * l - 1)) * s;
  const double hp = hue / 60.0;
  const double x = c * (1 - std::fabs(std::fmod(hp, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  if (hp < 1)
    r = c, g = x;
  else if (hp < 2)
    r = x, g = c;
  else if (hp < 3)
    g = c, b = x;
  else if (hp < 4)
    g = x, b = c;
  else if (hp < 5)
    r = x, b = c;
  else
    r = c, b = x;
  const double m = l - c / 2;
  char hex[8];
  std::snprintf(hex, sizeof hex, "#%02x%02x%02x", static_cast<int>((r + m) * 255 + 0.5),
                static_cast<int>((g + m) * 255 + 0.5), static_cast<int>((b + m) * 255 + 0.5));
  return hex;
}

bool light(const std::string& hex) {
  const int r = std::stoi(hex.substr(1, 2), nullptr, 16);
  const int g = std::stoi(hex.substr(3, 2), nullptr, 16);
  const int b = std::stoi(hex.substr(5, 2), nullptr, 16);
  return 0.299 * r + 0.587 * g + 0.114 * b > 150;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// <svg> opening, background and obstacles (one path), in map units.
void open_svg(std::ostream& o, const Grid& g, const SvgOptions& opt) {
  const int px = opt.cell_px > 0 ? opt.cell_px : std::max(4, 720 / std::max(g.width(), g.height()));
  const double h = g.height() + kHeader;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << g.width() << " " << num(h)
    << "\" width=\"" << g.width() * px << "\" height=\"" << static_cast<int>(h * px)
    << "\" font-family=\"sans-serif\">\n"
    << "<rect width=\"" << g.width() << "\" height=\"" << num(h) << "\" fill=\"#ffffff\"/>\n"
    << "<g transform=\"translate(0 " << kHeader << ")\">\n"
    << "<rect width=\"" << g.width() << "\" height=\"" << g.height()
    << "\" fill=\"#f4f4f4\" stroke=\"#bbbbbb\" stroke-width=\"0.04\"/>\n<path fill=\"#3a3a3a\" "
       "d=\"";
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width();) {
      if (g.is_free(x, y)) {
        ++x;
        continue;
      }
      int run = 1;
      while (x + run < g.width() && !g.is_free(x + run, y)) ++run;
      o << "M" << x << " " << y << "h" << run << "v1h-" << run << "z";
      x += run;
    }
  o << "\"/>\n";
}

double text_size(int agents) { return agents < 100 ? 0.5 : agents < 1000 ? 0.36 : 0.28; }

void goal_marks(std::ostream& o, const std::vector<Cell>& goals) {
  o << "<g id=\"goals\" fill-opacity=\"0.35\" stroke-width=\"0.08\">\n";
  for (size_t i = 0; i < goals.size(); ++i) {
    const std::string c = agent_colour(static_cast<int>(i));
    o << "<rect x=\"" << num(goals[i].x + 0.2) << "\" y=\"" << num(goals[i].y + 0.2)
      << "\" width=\"0.6\" height=\"0.6\" fill=\"" << c << "\" stroke=\"" << c << "\"/>\n";
  }
  o << "</g>\n";
}

// Agent i's disc and id, centred at (0, 0) (its <g> places it).
void agent_disc(std::ostream& o, int i, int agents, bool marked) {
  const std::string c = agent_colour(i);
  o << "<circle r=\"0.42\" fill=\"" << c << "\""
    << (marked ? " stroke=\"#000000\" stroke-width=\"0.1\" stroke-dasharray=\"0.15 0.1\"" : "")
    << "/><text text-anchor=\"middle\" dominant-baseline=\"central\" font-size=\""
    << text_size(agents) << "\" fill=\"" << (light(c) ? "#000000" : "#ffffff") << "\">" << i
    << "</text>";
}

void header(std::ostream& o, const SvgOptions& opt, double y) {
  if (!opt.title.empty())
    o << "<text x=\"0.2\" y=\"" << num(y) << "\" font-size=\"0.6\">" << escape_xml(opt.title)
      << "</text>\n";
}

}  // namespace

std::string agent_colour(int i) {
  return hsl_hex(std::fmod(i * 137.50776405, 360.0));  // the golden angle
}

std::string render_instance_svg(const Grid& grid, const std::vector<Cell>& starts,
                                const std::vector<Cell>& goals, const SvgOptions& opt) {
  if (starts.size() != goals.size()) throw Error("render: starts and goals differ in number");
  std::ostringstream o;
  open_svg(o, grid, opt);
  goal_marks(o, goals);
  o << "<g id=\"agents\">\n";
  const int n = static_cast<int>(starts.size());
  for (int i = 0; i < n; ++i) {
    o << "<g transform=\"translate(" << num(starts[i].x + 0.5) << " " << num(starts[i].y + 0.5)
      << ")\">";
    agent_disc(o, i, n, !opt.marked.empty() && opt.marked[i]);
    o << "</g>\n";
  }
  o << "</g>\n</g>\n";
  header(o, opt, 0.75);
  o << "<text x=\"0.2\" y=\"1.4\" font-size=\"0.45\" fill=\"#555555\">" << n
    << " agents: discs at their starts, squares at their goals</text>\n</svg>\n";
  return o.str();
}

std::string render_solution_svg(const Grid& grid, const std::vector<Cell>& goals,
                                const std::vector<std::vector<Cell>>& steps,
                                const SvgOptions& opt) {
  if (steps.empty()) throw Error("render: the solution has no timesteps");
  const size_t n = goals.size();
  for (size_t t = 0; t < steps.size(); ++t)
    if (steps[t].size() != n)
      throw Error("render: timestep " + std::to_string(t) + " has " +
                  std::to_string(steps[t].size()) + " agents, not " + std::to_string(n));
  const int makespan = static_cast<int>(steps.size()) - 1;
  const double dur = std::max(1, makespan) * opt.seconds_per_step;
  const std::string timing = "dur=\"" + num(dur) + "s\" repeatCount=\"indefinite\"";
  std::ostringstream o;
  open_svg(o, grid, opt);
  goal_marks(o, goals);
  o << "<g id=\"agents\">\n";
  for (size_t i = 0; i < n; ++i) {
    o << "<g class=\"agent\" data-agent=\"" << i << "\" transform=\"translate("
      << num(steps[0][i].x + 0.5) << " " << num(steps[0][i].y + 0.5)
      << ")\"><animateTransform attributeName=\"transform\" type=\"translate\" calcMode=\"linear\" "
      << timing << " values=\"";
    for (size_t t = 0; t < steps.size(); ++t)
      o << (t ? ";" : "") << num(steps[t][i].x + 0.5) << " " << num(steps[t][i].y + 0.5);
    o << "\"/>";
    agent_disc(o, static_cast<int>(i), static_cast<int>(n), !opt.marked.empty() && opt.marked[i]);
    o << "</g>\n";
  }
  o << "</g>\n</g>\n";
  header(o, opt, 0.75);
  // The step counter: one text per timestep, visible around its key time.
  o << "<g id=\"steps\" font-size=\"0.5\" fill=\"#222222\">\n";
  for (int t = 0; t <= makespan; ++t) {
    const double a = makespan > 0 ? std::max(0.0, (t - 0.5) / makespan) : 0.0;
    const double b = makespan > 0 ? std::min(1.0, (t + 0.5) / makespan) : 1.0;
    std::string values = "hidden;visible;hidden", times = "0;" + num(a) + ";" + num(b);
    if (a <= 0) values = "visible;hidden", times = "0;" + num(b);
    if (b >= 1)
      values = a <= 0 ? "visible" : "hidden;visible", times = a <= 0 ? "0" : "0;" + num(a);
    o << "<text x=\"" << num(grid.width() - 0.2) << "\" y=\"1.4\" text-anchor=\"end\" "
      << "visibility=\"" << (t == 0 ? "visible" : "hidden") << "\">t = " << t << " / " << makespan
      << "<animate attributeName=\"visibility\" calcMode=\"discrete\" " << timing << " values=\""
      << values << "\" keyTimes=\"" << times << "\"/></text>\n";
  }
  o << "</g>\n<text x=\"0.2\" y=\"1.4\" font-size=\"0.45\" fill=\"#555555\">" << n
    << " agents, makespan " << makespan
    << (opt.marked.empty() ? "" : ", dashed: " + escape_xml(opt.marked_label))
    << "; click to pause</text>\n"
    << "<script><![CDATA[document.documentElement.addEventListener('click', function () {"
       " var s = document.documentElement;"
       " if (s.animationsPaused()) s.unpauseAnimations(); else s.pauseAnimations(); });]]>"
       "</script>\n</svg>\n";
  return o.str();
}

}  // namespace lagat
