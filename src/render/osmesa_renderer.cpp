// The only file of the project that includes OSMesa / OpenGL headers.
//
// Every GL entry point is loaded through OSMesaGetProcAddress() into a per-object table
// (GlApi), never called by name: when ViSP's ar/robot modules put the system libGL/libOpenGL
// (glvnd) on the link line before libOSMesa, GL symbols resolved by name go to glvnd,
// which has no current context, so every call is silently a no-op and GL_RENDERER is NULL.
// The OSMesa* functions themselves exist only in libOSMesa, so they are safe to call by name.
#include "episervo/render/osmesa_renderer.h"

#include <GL/osmesa.h>  // includes GL/gl.h
// (after osmesa.h, which defines the GL types it uses)
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "episervo/render/texture.h"
#include "scene_geometry.h"

namespace episervo {
namespace render {

namespace {

static_assert(sizeof(vpRGBa) == 4, "vpRGBa must be 4 packed bytes (R, G, B, A)");

// clang-format off
#define EPISERVO_GL_FUNCTIONS(X)                                                                  \
  X(glGetString) X(glGetError) X(glGetFloatv) X(glViewport) X(glClearColor) X(glClear)             \
  X(glColorMask) X(glEnable) X(glDisable) X(glDepthFunc) X(glMatrixMode) X(glLoadMatrixd)          \
  X(glLoadIdentity) X(glBegin) X(glEnd) X(glVertex3d) X(glTexCoord2d) X(glColor3d) X(glColor3ub)   \
  X(glGenTextures) X(glBindTexture) X(glTexImage2D) X(glTexParameteri) X(glTexParameterf)          \
  X(glPixelStorei) X(glFinish) X(glTexEnvi) X(glShadeModel) X(glGenLists) X(glNewList)             \
  X(glEndList) X(glCallList) X(glHint) X(glReadPixels)
// clang-format on

/// The GL functions used, loaded from OSMesa (see the top of this file).
struct GlApi {
#define EPISERVO_GL_MEMBER(name) decltype(&::name) name = nullptr;
  EPISERVO_GL_FUNCTIONS(EPISERVO_GL_MEMBER)
#undef EPISERVO_GL_MEMBER
  PFNGLGENERATEMIPMAPPROC glGenerateMipmap = nullptr;

  void load() {
#define EPISERVO_GL_LOAD(name)                                                         \
  name = reinterpret_cast<decltype(name)>(OSMesaGetProcAddress(#name));                \
  if (name == nullptr) throw std::runtime_error("OsmesaRenderer: OSMesa has no " #name);
    EPISERVO_GL_FUNCTIONS(EPISERVO_GL_LOAD)
    EPISERVO_GL_LOAD(glGenerateMipmap)
#undef EPISERVO_GL_LOAD
  }
};

#undef EPISERVO_GL_FUNCTIONS

constexpr unsigned int kMaxImageSide = 4096;
constexpr double kAmbient = 0.5;  // share of the light that does not depend on the face's orientation

bool finite3(const std::array<double, 3>& a) {
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

void validateScene(const vision::Scene& scene) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("OsmesaRenderer: scene " + what); };
  for (std::size_t i = 0; i < scene.landmarks.size(); ++i) {
    if (!finite3(scene.landmarks[i].position)) fail("landmark " + std::to_string(i) + ": position not finite");
  }
  for (std::size_t i = 0; i < scene.quads.size(); ++i) {
    const vision::Quad& q = scene.quads[i];
    if (!finite3(q.corner) || !finite3(q.u_edge) || !finite3(q.v_edge)) {
      fail("quad " + std::to_string(i) + ": a vertex is not finite");
    }
    texturePeriod(q.texture);
  }
  for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
    const vision::Box& b = scene.boxes[i];
    if (!finite3(b.center) || !finite3(b.size) || !std::isfinite(b.yaw)) {
      fail("box " + std::to_string(i) + ": not finite");
    }
    if (!(b.size[0] > 0.0 && b.size[1] > 0.0 && b.size[2] > 0.0)) {
      fail("box " + std::to_string(i) + ": size must be > 0 on each axis");
    }
    texturePeriod(b.texture);
  }
  if (scene.ground.enabled) {
    if (!std::isfinite(scene.ground.height)) fail("ground: height not finite");
    if (!(scene.ground.half_extent > 0.0) || !std::isfinite(scene.ground.half_extent)) {
      fail("ground: half_extent must be finite and > 0");
    }
    texturePeriod(scene.ground.texture);
  }
}

/// Identifies a GL texture: procedural patterns by kind and colours, files by path; and
/// whether it repeats (patterns, ground tiles) or is clamped (an image spanning one face).
using TextureKey = std::tuple<int, std::uint32_t, std::uint32_t, std::string, bool>;

std::uint32_t packed(const vpRGBa& c) {
  return (std::uint32_t(c.R) << 16) | (std::uint32_t(c.G) << 8) | std::uint32_t(c.B);
}

TextureKey keyOf(const vision::Texture& t, bool repeat) {
  if (t.kind == vision::Texture::Kind::Image) return TextureKey{3, 0u, 0u, t.image_path, repeat};
  return TextureKey{static_cast<int>(t.kind), packed(toRGBa(t.color_a)), packed(toRGBa(t.color_b)), {}, true};
}

/// Image files repeat only on the ground; patterns always repeat.
enum class Wrap { Repeat, ClampImage };

}  // namespace

void OsmesaRendererOptions::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("OsmesaRendererOptions: " + what); };
  if (!std::isfinite(near_m) || !(near_m > 0.0)) fail("near_m must be finite and > 0");
  if (!std::isfinite(far_m) || !(far_m > near_m)) fail("far_m must be finite and > near_m");
  if (!std::isfinite(marker_size_px) || marker_size_px < 1.0 || marker_size_px > 64.0) {
    fail("marker_size_px must be in [1, 64]");
  }
  if (!std::isfinite(marker_depth_bias) || marker_depth_bias < 0.0 || marker_depth_bias >= 0.5) {
    fail("marker_depth_bias must be in [0, 0.5)");
  }
  if (!std::isfinite(max_anisotropy) || max_anisotropy < 1.0) fail("max_anisotropy must be >= 1");
  if (pattern_size_px < 2 || pattern_size_px % 2 != 0 || pattern_size_px > 4096) {
    fail("pattern_size_px must be even, in [2, 4096]");
  }
}

std::array<double, 16> glProjectionMatrix(const vpCameraParameters& cam, unsigned int width,
                                          unsigned int height, double near_m, double far_m) {
  const double W = width, H = height, n = near_m, f = far_m;
  std::array<double, 16> P{};  // column-major: P[col * 4 + row]
  P[0 * 4 + 0] = 2.0 * cam.get_px() / W;
  P[1 * 4 + 1] = 2.0 * cam.get_py() / H;
  P[2 * 4 + 0] = 1.0 - 2.0 * (cam.get_u0() + 0.5) / W;
  P[2 * 4 + 1] = 2.0 * (cam.get_v0() + 0.5) / H - 1.0;
  P[2 * 4 + 2] = -(f + n) / (f - n);
  P[2 * 4 + 3] = -1.0;
  P[3 * 4 + 2] = -2.0 * f * n / (f - n);
  return P;
}

std::array<double, 16> glModelViewMatrix(const vpHomogeneousMatrix& cMw) {
  std::array<double, 16> M{};
  for (unsigned int row = 0; row < 4; ++row) {
    const double flip = (row == 1 || row == 2) ? -1.0 : 1.0;  // ViSP (y down, z forward) -> GL
    for (unsigned int col = 0; col < 4; ++col) M[col * 4 + row] = flip * cMw[row][col];
  }
  return M;
}

struct OsmesaRenderer::Impl {
  vision::Scene scene;
  vpCameraParameters camera;
  OsmesaRendererOptions options;
  unsigned int width = 0;
  unsigned int height = 0;

  OSMesaContext context = nullptr;
  std::vector<std::uint32_t> buffer;  // RGBA8, row 0 at the top (OSMESA_Y_UP = 0)
  GlApi gl;
  std::string gl_renderer;
  std::string gl_version;
  GLuint static_list = 0;
  std::map<TextureKey, GLuint> textures;
  float anisotropy = 1.0f;
  std::array<double, 16> projection{};
  vpRGBa background;
  bool rendered = false;
  std::vector<float> depth;  // window depths of the last render, GL rows (bottom-up)

  ~Impl() {
    if (context != nullptr) {
      if (OSMesaGetCurrentContext() == context) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
      OSMesaDestroyContext(context);  // frees the context's textures and display list
    }
  }

  void makeCurrent() {
    if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, static_cast<GLsizei>(width),
                           static_cast<GLsizei>(height))) {
      throw std::runtime_error("OsmesaRenderer: OSMesaMakeCurrent failed");
    }
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // buffer row 0 = top row of the image
  }

  void createContext() {
    context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (context == nullptr) throw std::runtime_error("OsmesaRenderer: OSMesaCreateContextExt failed");
    buffer.assign(std::size_t(width) * height, 0u);
    makeCurrent();
    gl.load();
    const GLubyte* name = gl.glGetString(GL_RENDERER);
    const GLubyte* version = gl.glGetString(GL_VERSION);
    if (name == nullptr || version == nullptr) {
      throw std::runtime_error("OsmesaRenderer: GL_RENDERER is NULL: no usable OSMesa context");
    }
    gl_renderer = reinterpret_cast<const char*>(name);
    gl_version = reinterpret_cast<const char*>(version);
    const GLubyte* extensions = gl.glGetString(GL_EXTENSIONS);
    if (extensions != nullptr && options.max_anisotropy > 1.0 &&
        std::strstr(reinterpret_cast<const char*>(extensions), "GL_EXT_texture_filter_anisotropic")) {
      GLfloat max_supported = 1.0f;
      gl.glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &max_supported);
      anisotropy = std::min(static_cast<float>(options.max_anisotropy), max_supported);
    }
  }

  /// 0 for a solid colour, else the GL texture of \p t (uploaded once per distinct image).
  GLuint textureFor(const vision::Texture& t, Wrap wrap) {
    if (t.kind == vision::Texture::Kind::Solid) return 0;
    const bool repeat = wrap == Wrap::Repeat || t.kind != vision::Texture::Kind::Image;
    const TextureKey key = keyOf(t, repeat);
    const auto found = textures.find(key);
    if (found != textures.end()) return found->second;
    const vpImage<vpRGBa> image = textureImage(t, options.pattern_size_px);
    GLuint id = 0;
    gl.glGenTextures(1, &id);
    gl.glBindTexture(GL_TEXTURE_2D, id);
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, static_cast<GLsizei>(image.getWidth()),
                    static_cast<GLsizei>(image.getHeight()), 0, GL_RGBA, GL_UNSIGNED_BYTE, image.bitmap);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    if (options.mipmaps) {
      gl.glGenerateMipmap(GL_TEXTURE_2D);
      gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    } else {
      gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    }
    if (anisotropy > 1.0f) gl.glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, anisotropy);
    textures.emplace(key, id);
    return id;
  }

  double shadeOf(const detail::Vec3& normal) const {
    if (!options.shading) return 1.0;
    static constexpr detail::Vec3 kTowardLight{0.35, -1.0, -0.6};  // from above (y is down), behind the target
    const double c = std::abs(detail::dot(normal, kTowardLight)) / detail::norm(kTowardLight);
    return kAmbient + (1.0 - kAmbient) * c;
  }

  /// Emits one textured or coloured rectangle. (s, t) texture coordinates at the corner
  /// and their increments along u and v.
  void emitFace(const detail::Face& f, const vision::Texture& texture, Wrap wrap, double s0, double t0,
                double ds, double dt) {
    const GLuint id = textureFor(texture, wrap);
    const double shade = shadeOf(f.normal);
    if (id != 0) {
      gl.glEnable(GL_TEXTURE_2D);
      gl.glBindTexture(GL_TEXTURE_2D, id);
      gl.glColor3d(shade, shade, shade);
    } else {
      gl.glDisable(GL_TEXTURE_2D);
      gl.glColor3d(texture.color_a[0] * shade, texture.color_a[1] * shade, texture.color_a[2] * shade);
    }
    const detail::Vec3 p1 = detail::add(f.corner, f.u);
    const detail::Vec3 p2 = detail::add(p1, f.v);
    const detail::Vec3 p3 = detail::add(f.corner, f.v);
    gl.glBegin(GL_QUADS);
    gl.glTexCoord2d(s0, t0);
    gl.glVertex3d(f.corner[0], f.corner[1], f.corner[2]);
    gl.glTexCoord2d(s0 + ds, t0);
    gl.glVertex3d(p1[0], p1[1], p1[2]);
    gl.glTexCoord2d(s0 + ds, t0 + dt);
    gl.glVertex3d(p2[0], p2[1], p2[2]);
    gl.glTexCoord2d(s0, t0 + dt);
    gl.glVertex3d(p3[0], p3[1], p3[2]);
    gl.glEnd();
  }

  /// A face of a quad or box: an image spans it once, a pattern repeats every period.
  void emitSurface(const detail::Face& f, const vision::Texture& texture) {
    if (texture.kind == vision::Texture::Kind::Image) {
      emitFace(f, texture, Wrap::ClampImage, 0.0, 0.0, 1.0, 1.0);
    } else {
      const double period = texturePeriod(texture);
      emitFace(f, texture, Wrap::Repeat, 0.0, 0.0, detail::norm(f.u) / period, detail::norm(f.v) / period);
    }
  }

  void compileStaticGeometry() {
    // Upload every texture first: no texture object is created inside the display list.
    if (scene.ground.enabled && options.draw_ground) textureFor(scene.ground.texture, Wrap::Repeat);
    for (const vision::Quad& q : scene.quads) textureFor(q.texture, Wrap::ClampImage);
    for (const vision::Box& b : scene.boxes) textureFor(b.texture, Wrap::ClampImage);

    static_list = gl.glGenLists(1);
    if (static_list == 0) throw std::runtime_error("OsmesaRenderer: glGenLists failed");
    gl.glNewList(static_list, GL_COMPILE);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    if (scene.ground.enabled && options.draw_ground) {
      const double e = scene.ground.half_extent, y = scene.ground.height;
      const double period = texturePeriod(scene.ground.texture);
      const detail::Face floor{{-e, y, -e}, {2 * e, 0, 0}, {0, 0, 2 * e}, {0, -1, 0}};
      // Texture coordinates in world metres / period: the pattern is anchored at the origin.
      emitFace(floor, scene.ground.texture, Wrap::Repeat, -e / period, -e / period, 2 * e / period, 2 * e / period);
    }
    for (const vision::Quad& q : scene.quads) emitSurface(detail::quadFace(q), q.texture);
    for (const vision::Box& b : scene.boxes) {
      for (const detail::Face& f : detail::boxFaces(b)) emitSurface(f, b.texture);
    }
    gl.glDisable(GL_TEXTURE_2D);
    gl.glEndList();
  }

  void drawLandmarks(const vpHomogeneousMatrix& cMw) {
    const double W = width, H = height, n = options.near_m, f = options.far_m;
    // Window coordinates straight through: x, y in pixels (GL window, y up), z = window depth.
    const std::array<double, 16> ortho = {2.0 / W, 0, 0, 0, 0, 2.0 / H, 0, 0, 0, 0, 2.0, 0, -1.0, -1.0, -1.0, 1.0};
    gl.glMatrixMode(GL_PROJECTION);
    gl.glLoadMatrixd(ortho.data());
    gl.glMatrixMode(GL_MODELVIEW);
    gl.glLoadIdentity();
    gl.glDisable(GL_TEXTURE_2D);
    gl.glDepthFunc(GL_LEQUAL);
    // A marker covers the n x n pixels nearest to the projection, its edges on pixel
    // boundaries: no rasterisation rule or sub-pixel snapping can move it, and the centroid
    // of its pixels is the projection rounded to the pixel grid (error <= 0.5 px per axis).
    const double n_px = std::max(1.0, std::round(options.marker_size_px));
    const double half = 0.5 * n_px;
    const double px = camera.get_px(), py = camera.get_py(), u0 = camera.get_u0(), v0 = camera.get_v0();
    gl.glBegin(GL_QUADS);
    for (const vision::Landmark& lm : scene.landmarks) {
      const double* p = lm.position.data();
      const double X = cMw[0][0] * p[0] + cMw[0][1] * p[1] + cMw[0][2] * p[2] + cMw[0][3];
      const double Y = cMw[1][0] * p[0] + cMw[1][1] * p[1] + cMw[1][2] * p[2] + cMw[1][3];
      const double Z = cMw[2][0] * p[0] + cMw[2][1] * p[1] + cMw[2][2] * p[2] + cMw[2][3];
      if (!(Z >= n && Z <= f)) continue;
      const double u = u0 + px * X / Z, v = v0 + py * Y / Z;  // exactly ViSP's projection
      if (u < -half - 1.0 || u > W + half || v < -half - 1.0 || v > H + half) continue;
      const double xw = u + 0.5, yw = H - v - 0.5;  // GL window coordinates (y up)
      const double x0 = std::round(xw - half), y0 = std::round(yw - half);
      const double Zb = std::max(n, Z * (1.0 - options.marker_depth_bias));
      const double zw = std::clamp(0.5 * (((f + n) - 2.0 * f * n / Zb) / (f - n) + 1.0), 0.0, 1.0);
      const vpRGBa c = toRGBa(lm.color);
      gl.glColor3ub(c.R, c.G, c.B);
      gl.glVertex3d(x0, y0, zw);
      gl.glVertex3d(x0 + n_px, y0, zw);
      gl.glVertex3d(x0 + n_px, y0 + n_px, zw);
      gl.glVertex3d(x0, y0 + n_px, zw);
    }
    gl.glEnd();
  }

  void draw(const vpHomogeneousMatrix& cMw, vpImage<vpRGBa>& image) {
    makeCurrent();
    gl.glViewport(0, 0, static_cast<GLsizei>(width), static_cast<GLsizei>(height));
    gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.glClearColor(background.R / 255.0f, background.G / 255.0f, background.B / 255.0f, 1.0f);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);  // alpha stays opaque
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthFunc(GL_LESS);
    gl.glShadeModel(GL_FLAT);
    gl.glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    gl.glMatrixMode(GL_PROJECTION);
    gl.glLoadMatrixd(projection.data());
    gl.glMatrixMode(GL_MODELVIEW);
    const std::array<double, 16> modelview = glModelViewMatrix(cMw);
    gl.glLoadMatrixd(modelview.data());
    gl.glCallList(static_list);
    if (options.draw_landmarks && !scene.landmarks.empty()) drawLandmarks(cMw);
    gl.glFinish();  // OSMesa copies the frame into `buffer` here
    const GLenum error = gl.glGetError();
    if (error != GL_NO_ERROR) {
      std::ostringstream msg;
      msg << "OsmesaRenderer: GL error 0x" << std::hex << error;
      throw std::runtime_error(msg.str());
    }
    std::memcpy(static_cast<void*>(image.bitmap), buffer.data(), buffer.size() * sizeof(std::uint32_t));
    rendered = true;
  }

  bool readDepth(vpImage<float>& out) {
    if (!rendered) return false;
    makeCurrent();
    depth.resize(std::size_t(width) * height);
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.glReadPixels(0, 0, static_cast<GLsizei>(width), static_cast<GLsizei>(height), GL_DEPTH_COMPONENT, GL_FLOAT,
                    depth.data());
    const GLenum error = gl.glGetError();
    if (error != GL_NO_ERROR) {
      std::ostringstream msg;
      msg << "OsmesaRenderer: GL error 0x" << std::hex << error << " reading the depth buffer";
      throw std::runtime_error(msg.str());
    }
    const double n = options.near_m, f = options.far_m;
    for (unsigned int i = 0; i < height; ++i) {
      const float* row = depth.data() + std::size_t(height - 1 - i) * width;  // GL rows are bottom-up
      for (unsigned int j = 0; j < width; ++j) {
        const double d = row[j];
        out[i][j] = d >= 1.0 ? std::numeric_limits<float>::infinity()
                             : static_cast<float>(2.0 * f * n / ((f + n) - (2.0 * d - 1.0) * (f - n)));
      }
    }
    return true;
  }
};

OsmesaRenderer::OsmesaRenderer(const vision::Scene& scene, const vpCameraParameters& camera,
                               unsigned int width, unsigned int height, const OsmesaRendererOptions& options)
    : Renderer(width, height), impl_(std::make_unique<Impl>()) {
  if (width > kMaxImageSide || height > kMaxImageSide) {
    throw std::invalid_argument("OsmesaRenderer: image size above 4096 px");
  }
  const double px = camera.get_px(), py = camera.get_py();
  if (!std::isfinite(px) || !(px > 0.0) || !std::isfinite(py) || !(py > 0.0) ||
      !std::isfinite(camera.get_u0()) || !std::isfinite(camera.get_v0())) {
    throw std::invalid_argument("OsmesaRenderer: camera intrinsics must be finite, with px, py > 0");
  }
  options.validate();
  validateScene(scene);
  Impl& d = *impl_;
  d.scene = scene;
  d.camera = camera;
  d.options = options;
  d.width = width;
  d.height = height;
  d.background = toRGBa(scene.background);
  d.projection = glProjectionMatrix(camera, width, height, options.near_m, options.far_m);
  d.createContext();
  d.compileStaticGeometry();
  const GLenum error = d.gl.glGetError();
  if (error != GL_NO_ERROR) {
    std::ostringstream msg;
    msg << "OsmesaRenderer: GL error 0x" << std::hex << error << " while loading the scene";
    throw std::runtime_error(msg.str());
  }
}

OsmesaRenderer::~OsmesaRenderer() = default;

const std::string& OsmesaRenderer::glRenderer() const { return impl_->gl_renderer; }
const std::string& OsmesaRenderer::glVersion() const { return impl_->gl_version; }
const vpCameraParameters& OsmesaRenderer::camera() const { return impl_->camera; }
const OsmesaRendererOptions& OsmesaRenderer::options() const { return impl_->options; }

void OsmesaRenderer::doRender(const vpHomogeneousMatrix& cMw, vpImage<vpRGBa>& image) { impl_->draw(cMw, image); }

bool OsmesaRenderer::doReadDepth(vpImage<float>& depth_m) { return impl_->readDepth(depth_m); }

}  // namespace render
}  // namespace episervo
