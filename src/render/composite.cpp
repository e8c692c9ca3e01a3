#include "episervo/render/composite.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <visp3/core/vpFont.h>
#include <visp3/core/vpImageDraw.h>
#include <visp3/core/vpImagePoint.h>

#include "episervo/render/renderer.h"
#include "scene_geometry.h"

namespace episervo {
namespace render {

namespace {

struct P2 {
  double u;
  double v;
};

bool finite(const PixelPoint& p) { return std::isfinite(p.u) && std::isfinite(p.v); }

/// Liang-Barsky clipping of the segment a-b to [0, W-1] x [0, H-1]. False if nothing is left.
bool clipSegment(P2& a, P2& b, double W, double H) {
  if (!std::isfinite(a.u) || !std::isfinite(a.v) || !std::isfinite(b.u) || !std::isfinite(b.v)) return false;
  double t0 = 0.0, t1 = 1.0;
  const double du = b.u - a.u, dv = b.v - a.v;
  const double p[4] = {-du, du, -dv, dv};
  const double q[4] = {a.u, (W - 1.0) - a.u, a.v, (H - 1.0) - a.v};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
    } else {
      const double t = q[k] / p[k];
      if (p[k] < 0.0) {
        if (t > t1) return false;
        t0 = std::max(t0, t);
      } else {
        if (t < t0) return false;
        t1 = std::min(t1, t);
      }
    }
  }
  const P2 a0 = a;
  a = P2{a0.u + t0 * du, a0.v + t0 * dv};
  b = P2{a0.u + t1 * du, a0.v + t1 * dv};
  return true;
}

vpImagePoint ip(const P2& p) { return vpImagePoint(std::round(p.v), std::round(p.u)); }

void line(vpImage<vpRGBa>& I, P2 a, P2 b, const vpColor& color, unsigned int thickness = 1) {
  if (!clipSegment(a, b, I.getWidth(), I.getHeight())) return;
  vpImageDraw::drawLine(I, ip(a), ip(b), color, thickness);
}

void polyline(vpImage<vpRGBa>& I, const std::vector<P2>& pts, const vpColor& color, unsigned int thickness,
              bool closed) {
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) line(I, pts[k], pts[k + 1], color, thickness);
  if (closed && pts.size() > 2) line(I, pts.back(), pts.front(), color, thickness);
}

/// Even-odd scanline fill; pixel (i, j) is filled when its centre (u = j, v = i) is inside.
void fillPolygon(vpImage<vpRGBa>& I, const std::vector<P2>& pts, const vpColor& color) {
  if (pts.size() < 3) return;
  double vmin = pts[0].v, vmax = pts[0].v;
  for (const P2& p : pts) {
    if (!std::isfinite(p.u) || !std::isfinite(p.v)) return;
    vmin = std::min(vmin, p.v);
    vmax = std::max(vmax, p.v);
  }
  const int H = static_cast<int>(I.getHeight()), W = static_cast<int>(I.getWidth());
  const int i0 = std::max(0, static_cast<int>(std::ceil(vmin))), i1 = std::min(H - 1, static_cast<int>(std::floor(vmax)));
  const vpRGBa c(color.R, color.G, color.B, vpRGBa::alpha_default);
  std::vector<double> xs;
  for (int i = i0; i <= i1; ++i) {
    xs.clear();
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const P2& a = pts[k];
      const P2& b = pts[(k + 1) % pts.size()];
      if ((a.v <= i && b.v > i) || (b.v <= i && a.v > i)) xs.push_back(a.u + (i - a.v) * (b.u - a.u) / (b.v - a.v));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int j0 = std::max(0, static_cast<int>(std::ceil(xs[k])));
      const int j1 = std::min(W - 1, static_cast<int>(std::floor(xs[k + 1])));
      for (int j = j0; j <= j1; ++j) I[i][j] = c;
    }
  }
}

void cross(vpImage<vpRGBa>& I, const P2& p, double size, const vpColor& color, unsigned int thickness) {
  const double h = 0.5 * size;
  line(I, {p.u - h, p.v}, {p.u + h, p.v}, color, thickness);
  line(I, {p.u, p.v - h}, {p.u, p.v + h}, color, thickness);
}

void square(vpImage<vpRGBa>& I, const P2& p, double size, const vpColor& color) {
  const double h = 0.5 * size;
  polyline(I, {{p.u - h, p.v - h}, {p.u + h, p.v - h}, {p.u + h, p.v + h}, {p.u - h, p.v + h}}, color, 1, true);
}

/// An arrow from \p tail to \p tip, the head at the tip.
void arrow(vpImage<vpRGBa>& I, const P2& tail, const P2& tip, const vpColor& color, unsigned int thickness) {
  line(I, tail, tip, color, thickness);
  const double du = tip.u - tail.u, dv = tip.v - tail.v, l = std::hypot(du, dv);
  if (l <= 0.0) return;
  const double ux = du / l, vy = dv / l, head = std::min(10.0, 0.5 * l);
  const P2 back{tip.u - head * ux, tip.v - head * vy};
  fillPolygon(I, {tip, {back.u - 0.5 * head * vy, back.v + 0.5 * head * ux}, {back.u + 0.5 * head * vy, back.v - 0.5 * head * ux}},
              color);
}

std::unique_ptr<vpFont> makeFont(unsigned int height) {
  return std::make_unique<vpFont>(std::max(8u, height), vpFont::GENERIC_MONOSPACE);
}

/// Text with its top-left corner at (u, v), kept inside the image.
void text(vpImage<vpRGBa>& I, const vpFont& font, const std::string& s, double u, double v, const vpColor& color,
          const vpColor& background) {
  if (s.empty() || I.getWidth() < 8 || I.getHeight() < 8) return;
  const vpImagePoint size = font.getMeasure(s);  // (i = height, j = width)
  const double max_u = std::max(0.0, I.getWidth() - size.get_j() - 1.0);
  const double max_v = std::max(0.0, I.getHeight() - size.get_i() - 1.0);
  font.drawText(I, s, vpImagePoint(std::clamp(v, 0.0, max_v), std::clamp(u, 0.0, max_u)), color, background);
}

std::string formatNumber(double x, int precision) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << x;
  return out.str();
}

/// Map transform: world (x, z) -> map pixel (u, v), +z up.
struct MapTransform {
  double scale;  // [px/m]
  double cu, cv, cx, cz;
  P2 operator()(double x, double z) const { return P2{cu + scale * (x - cx), cv - scale * (z - cz)}; }
};

/// A filled triangle at pose (x, z, phi), pointing along (-sin phi, cos phi).
void poseTriangle(vpImage<vpRGBa>& I, const MapTransform& T, const geometry::Pose2& pose, double length_px,
                  const vpColor& fill, const vpColor& outline) {
  const P2 c = T(pose.x, pose.z);
  const double du = -std::sin(pose.phi), dv = -std::cos(pose.phi);  // +z is up: v decreases
  const double nu = -dv, nv = du;
  const double L = length_px;
  const std::vector<P2> tri = {{c.u + 0.6 * L * du, c.v + 0.6 * L * dv},
                               {c.u - 0.4 * L * du + 0.35 * L * nu, c.v - 0.4 * L * dv + 0.35 * L * nv},
                               {c.u - 0.4 * L * du - 0.35 * L * nu, c.v - 0.4 * L * dv - 0.35 * L * nv}};
  fillPolygon(I, tri, fill);
  polyline(I, tri, outline, 1, true);
}

vpColor toColor(const vision::Color& c) {
  const vpRGBa rgba = toRGBa(c);
  return vpColor(rgba.R, rgba.G, rgba.B);
}

vpColor footprintColor(const vision::Texture& t) {
  if (t.kind == vision::Texture::Kind::Image) return vpColor(150, 150, 150);
  if (t.kind == vision::Texture::Kind::Solid) return toColor(t.color_a);
  vision::Color mix;
  for (int k = 0; k < 3; ++k) mix[k] = 0.5 * (t.color_a[k] + t.color_b[k]);
  return toColor(mix);
}

}  // namespace

ImageEpipole ImageEpipole::fromXCoordinate(double x_px, double u0, double v0) {
  if (std::isinf(x_px)) return atInfinity(x_px > 0.0 ? 1.0 : -1.0, 0.0);
  return atPixel(u0 + x_px, v0);
}

ImageEpipole ImageEpipole::fromHomogeneous(const vpColVector& e) {
  if (e.size() != 3) throw std::invalid_argument("ImageEpipole::fromHomogeneous: a 3-vector is required");
  return ImageEpipole{e[0], e[1], e[2]};
}

bool ImageEpipole::isAtInfinity() const { return std::abs(w) <= 1e-12 * std::max(std::abs(u), std::abs(v)) || w == 0.0; }

namespace {

void annotateWith(vpImage<vpRGBa>& image, const ViewAnnotation& a, const AnnotationStyle& style, const vpFont& font) {
  if (image.getWidth() == 0 || image.getHeight() == 0) return;
  const double W = image.getWidth(), H = image.getHeight();
  const double size = std::max(3u, style.point_size_px);
  const std::size_t pairs = std::min(a.current_points.size(), a.target_points.size());
  for (std::size_t k = 0; k < pairs; ++k) {
    const PixelPoint& c = a.current_points[k];
    const PixelPoint& t = a.target_points[k];
    if (finite(c) && finite(t)) line(image, {c.u, c.v}, {t.u, t.v}, style.correspondence_color);
  }
  for (const PixelPoint& t : a.target_points) {
    if (finite(t)) square(image, {t.u, t.v}, size, style.target_color);
  }
  for (const PixelPoint& c : a.current_points) {
    if (finite(c)) cross(image, {c.u, c.v}, size, style.current_color, 1);
  }

  if (a.current_epipole) {
    const ImageEpipole& e = *a.current_epipole;
    const bool infinite = e.isAtInfinity();
    const P2 ep = infinite ? P2{0.0, 0.0} : P2{e.u / e.w, e.v / e.w};
    const bool inside = !infinite && ep.u >= 0.0 && ep.u <= W - 1.0 && ep.v >= 0.0 && ep.v <= H - 1.0;
    if (inside) {
      cross(image, ep, 3.0 * size, style.epipole_color, 2);
      text(image, font, "e_c", ep.u + 0.5 * size + 2.0, ep.v + 2.0, style.epipole_color, style.text_background);
    } else if (std::isfinite(ep.u) && std::isfinite(ep.v) && std::isfinite(e.u) && std::isfinite(e.v)) {
      // An arrow at the border, on the ray from the image centre toward the epipole.
      const P2 c{0.5 * (W - 1.0), 0.5 * (H - 1.0)};
      double du = infinite ? e.u : ep.u - c.u, dv = infinite ? e.v : ep.v - c.v;
      const double l = std::hypot(du, dv);
      if (l > 0.0) {
        du /= l;
        dv /= l;
        const double margin = 4.0;
        double t = std::numeric_limits<double>::infinity();
        if (du > 0.0) t = std::min(t, (W - 1.0 - margin - c.u) / du);
        if (du < 0.0) t = std::min(t, (margin - c.u) / du);
        if (dv > 0.0) t = std::min(t, (H - 1.0 - margin - c.v) / dv);
        if (dv < 0.0) t = std::min(t, (margin - c.v) / dv);
        t = std::max(t, 0.0);
        const P2 tip{c.u + t * du, c.v + t * dv};
        const double L = std::min(40.0, t);
        const P2 tail{tip.u - L * du, tip.v - L * dv};
        arrow(image, tail, tip, style.epipole_color, 2);
        const std::string label = infinite ? "e_c inf" : "e_c u=" + formatNumber(ep.u, 0);
        const vpImagePoint m = font.getMeasure(label);  // (i = height, j = width)
        // The label is centred a little beyond the tail, toward the image centre.
        const double reach = 0.5 * std::hypot(m.get_i(), m.get_j()) + 4.0;
        text(image, font, label, tail.u - reach * du - 0.5 * m.get_j(), tail.v - reach * dv - 0.5 * m.get_i(),
             style.epipole_color, style.text_background);
      }
    }
  }

  std::string line_text = a.law.empty() ? std::string() : a.law + "  ";
  line_text += "t = " + formatNumber(a.time_s, 2) + " s";
  text(image, font, line_text, 4.0, 4.0, style.text_color, style.text_background);
}

}  // namespace

void annotateView(vpImage<vpRGBa>& image, const ViewAnnotation& annotation, const AnnotationStyle& style) {
  annotateWith(image, annotation, style, *makeFont(style.font_height_px));
}

void MapBounds::validate() const {
  if (!std::isfinite(x_min_m) || !std::isfinite(x_max_m) || !std::isfinite(z_min_m) || !std::isfinite(z_max_m) ||
      !(x_min_m < x_max_m) || !(z_min_m < z_max_m)) {
    throw std::invalid_argument("MapBounds: need finite bounds with x_min < x_max and z_min < z_max");
  }
}

MapBounds mapBounds(const vision::Scene& scene, const std::vector<geometry::Pose2>& poses, double margin_m) {
  double x0 = 0.0, x1 = 0.0, z0 = 0.0, z1 = 0.0;  // the target, at the origin
  auto include = [&](double x, double z) {
    if (!std::isfinite(x) || !std::isfinite(z)) return;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    z0 = std::min(z0, z);
    z1 = std::max(z1, z);
  };
  for (const vision::Landmark& l : scene.landmarks) include(l.position[0], l.position[2]);
  for (const vision::Quad& q : scene.quads) {
    const detail::Face f = detail::quadFace(q);
    const detail::Vec3 p1 = detail::add(f.corner, f.u), p3 = detail::add(f.corner, f.v), p2 = detail::add(p1, f.v);
    for (const detail::Vec3& p : {f.corner, p1, p2, p3}) include(p[0], p[2]);
  }
  for (const vision::Box& b : scene.boxes) {
    for (const detail::Vec3& p : detail::boxFootprint(b)) include(p[0], p[2]);
  }
  for (const geometry::Pose2& p : poses) include(p.x, p.z);
  const double m = std::isfinite(margin_m) ? std::max(0.0, margin_m) : 0.0;
  MapBounds b{x0 - m, x1 + m, z0 - m, z1 + m};
  if (b.x_max_m - b.x_min_m < 1.0) {
    const double c = 0.5 * (b.x_min_m + b.x_max_m);
    b.x_min_m = c - 0.5;
    b.x_max_m = c + 0.5;
  }
  if (b.z_max_m - b.z_min_m < 1.0) {
    const double c = 0.5 * (b.z_min_m + b.z_max_m);
    b.z_min_m = c - 0.5;
    b.z_max_m = c + 0.5;
  }
  return b;
}

namespace {

/// Sets every pixel of \p I to \p c (row 0 pixel by pixel, then row copies).
void fill(vpImage<vpRGBa>& I, const vpRGBa& c) {
  if (I.getSize() == 0) return;
  for (unsigned int j = 0; j < I.getWidth(); ++j) I.bitmap[j] = c;
  for (unsigned int i = 1; i < I.getHeight(); ++i) {
    std::memcpy(static_cast<void*>(I[i]), static_cast<const void*>(I[0]), I.getWidth() * sizeof(vpRGBa));
  }
}

void drawMapWith(const vision::Scene& scene, const std::vector<geometry::Pose2>& path, const geometry::Pose2& robot,
                 const MapBounds& bounds, unsigned int width, unsigned int height, const MapStyle& style,
                 const vpFont& font, vpImage<vpRGBa>& I) {
  if (width < 16 || height < 16) throw std::invalid_argument("drawMap: the map must be at least 16 x 16 px");
  bounds.validate();
  const vpRGBa bg(style.background.R, style.background.G, style.background.B, vpRGBa::alpha_default);
  I.resize(height, width);
  fill(I, bg);
  const double W = width, H = height;
  const double margin = std::min<double>(style.margin_px, 0.25 * std::min(W, H));
  const double sx = bounds.x_max_m - bounds.x_min_m, sz = bounds.z_max_m - bounds.z_min_m;
  MapTransform T;
  T.scale = std::min((W - 2.0 * margin) / sx, (H - 2.0 * margin) / sz);
  T.cu = 0.5 * (W - 1.0);
  T.cv = 0.5 * (H - 1.0);
  T.cx = 0.5 * (bounds.x_min_m + bounds.x_max_m);
  T.cz = 0.5 * (bounds.z_min_m + bounds.z_max_m);

  // Grid: the smallest 1-2-5 step at least 40 px wide.
  double step = 0.001;
  for (int k = 0; step * T.scale < 40.0 && k < 60; ++k) step *= (k % 3 == 1) ? 2.5 : 2.0;
  const double x_lo = T.cx - T.cu / T.scale, x_hi = T.cx + (W - T.cu) / T.scale;
  const double z_lo = T.cz - (H - T.cv) / T.scale, z_hi = T.cz + T.cv / T.scale;
  const vpColor axis_color(std::max(0, style.grid_color.R - 60), std::max(0, style.grid_color.G - 60),
                           std::max(0, style.grid_color.B - 60));
  for (double x = std::ceil(x_lo / step) * step; x <= x_hi; x += step) {
    line(I, T(x, z_lo), T(x, z_hi), std::abs(x) < 0.5 * step ? axis_color : style.grid_color);
  }
  for (double z = std::ceil(z_lo / step) * step; z <= z_hi; z += step) {
    line(I, T(x_lo, z), T(x_hi, z), std::abs(z) < 0.5 * step ? axis_color : style.grid_color);
  }

  for (const vision::Box& b : scene.boxes) {
    std::vector<P2> poly;
    for (const detail::Vec3& p : detail::boxFootprint(b)) poly.push_back(T(p[0], p[2]));
    fillPolygon(I, poly, footprintColor(b.texture));
    polyline(I, poly, style.outline_color, 1, true);
  }
  for (const vision::Quad& q : scene.quads) {
    const detail::Face f = detail::quadFace(q);
    const detail::Vec3 p1 = detail::add(f.corner, f.u), p3 = detail::add(f.corner, f.v), p2 = detail::add(p1, f.v);
    polyline(I, {T(f.corner[0], f.corner[2]), T(p1[0], p1[2]), T(p2[0], p2[2]), T(p3[0], p3[2])},
             footprintColor(q.texture), 2, true);
  }
  for (const vision::Landmark& l : scene.landmarks) {
    const P2 p = T(l.position[0], l.position[2]);
    fillPolygon(I, {{p.u - 1.5, p.v - 1.5}, {p.u + 1.5, p.v - 1.5}, {p.u + 1.5, p.v + 1.5}, {p.u - 1.5, p.v + 1.5}},
                toColor(l.color));
  }

  const double marker_px = std::max(10.0, style.robot_size_m * T.scale);
  poseTriangle(I, T, geometry::Pose2{0.0, 0.0, 0.0}, marker_px, style.target_color, style.outline_color);
  std::vector<P2> trace;
  trace.reserve(path.size());
  for (const geometry::Pose2& p : path) trace.push_back(T(p.x, p.z));
  polyline(I, trace, style.path_color, 2, false);
  poseTriangle(I, T, robot, marker_px, style.robot_color, style.outline_color);

  text(I, font, "grid " + formatNumber(step, step < 1.0 ? (step < 0.1 ? 2 : 1) : 0) + " m", 4.0, H,
       style.text_color, style.background);
}

void sideBySideInto(const vpImage<vpRGBa>& left, const vpImage<vpRGBa>& right, const vpRGBa& background,
                    vpImage<vpRGBa>& out) {
  const unsigned int W = left.getWidth() + right.getWidth();
  const unsigned int H = std::max(left.getHeight(), right.getHeight());
  out.resize(H, W);
  if (left.getHeight() != right.getHeight()) fill(out, background);
  for (unsigned int i = 0; i < left.getHeight(); ++i) {
    std::memcpy(static_cast<void*>(out[i]), static_cast<const void*>(left[i]), left.getWidth() * sizeof(vpRGBa));
  }
  for (unsigned int i = 0; i < right.getHeight(); ++i) {
    std::memcpy(static_cast<void*>(out[i] + left.getWidth()), static_cast<const void*>(right[i]),
                right.getWidth() * sizeof(vpRGBa));
  }
}

}  // namespace

vpImage<vpRGBa> drawMap(const vision::Scene& scene, const std::vector<geometry::Pose2>& path,
                        const geometry::Pose2& robot, const MapBounds& bounds, unsigned int width,
                        unsigned int height, const MapStyle& style) {
  vpImage<vpRGBa> I;
  drawMapWith(scene, path, robot, bounds, width, height, style, *makeFont(style.font_height_px), I);
  return I;
}

vpImage<vpRGBa> sideBySide(const vpImage<vpRGBa>& left, const vpImage<vpRGBa>& right, const vpRGBa& fill) {
  vpImage<vpRGBa> out;
  sideBySideInto(left, right, fill, out);
  return out;
}

struct FrameComposer::Impl {
  explicit Impl(const CompositeStyle& s)
      : style(s), annotation_font(makeFont(s.annotation.font_height_px)), map_font(makeFont(s.map.font_height_px)) {}
  CompositeStyle style;
  std::unique_ptr<vpFont> annotation_font;
  std::unique_ptr<vpFont> map_font;
  vpImage<vpRGBa> annotated;
  vpImage<vpRGBa> map;
  vpImage<vpRGBa> frame;
};

FrameComposer::FrameComposer(const CompositeStyle& style) : impl_(std::make_unique<Impl>(style)) {}
FrameComposer::~FrameComposer() = default;
FrameComposer::FrameComposer(FrameComposer&&) noexcept = default;
FrameComposer& FrameComposer::operator=(FrameComposer&&) noexcept = default;

const CompositeStyle& FrameComposer::style() const { return impl_->style; }

void FrameComposer::annotate(vpImage<vpRGBa>& image, const ViewAnnotation& annotation) const {
  annotateWith(image, annotation, impl_->style.annotation, *impl_->annotation_font);
}

void FrameComposer::drawMap(const vision::Scene& scene, const std::vector<geometry::Pose2>& path,
                            const geometry::Pose2& robot, const MapBounds& bounds, unsigned int width,
                            unsigned int height, vpImage<vpRGBa>& map) const {
  drawMapWith(scene, path, robot, bounds, width, height, impl_->style.map, *impl_->map_font, map);
}

const vpImage<vpRGBa>& FrameComposer::compose(const vpImage<vpRGBa>& view, const ViewAnnotation& annotation,
                                              const vision::Scene& scene, const std::vector<geometry::Pose2>& path,
                                              const geometry::Pose2& robot, const MapBounds& bounds) {
  if (view.getWidth() < 16 || view.getHeight() < 16) {
    throw std::invalid_argument("composeFrame: the view must be at least 16 x 16 px");
  }
  Impl& d = *impl_;
  d.annotated.resize(view.getHeight(), view.getWidth());
  std::memcpy(static_cast<void*>(d.annotated.bitmap), static_cast<const void*>(view.bitmap),
              view.getSize() * sizeof(vpRGBa));
  annotate(d.annotated, annotation);
  const unsigned int map_width = d.style.map_width_px == 0 ? view.getHeight() : d.style.map_width_px;
  drawMap(scene, path, robot, bounds, map_width, view.getHeight(), d.map);
  sideBySideInto(d.annotated, d.map, vpRGBa(255, 255, 255, vpRGBa::alpha_default), d.frame);
  return d.frame;
}

vpImage<vpRGBa> composeFrame(const vpImage<vpRGBa>& view, const ViewAnnotation& annotation,
                             const vision::Scene& scene, const std::vector<geometry::Pose2>& path,
                             const geometry::Pose2& robot, const MapBounds& bounds, const CompositeStyle& style) {
  FrameComposer composer(style);
  return composer.compose(view, annotation, scene, path, robot, bounds);
}

}  // namespace render
}  // namespace episervo
