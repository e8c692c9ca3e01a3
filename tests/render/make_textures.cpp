// Writes the small texture images of scenes/textures/ (deterministic; a few KB each).
// Not a test: build and run by hand when the textures must be regenerated:
//   cmake --build build --target episervo_make_textures && build/tests/render/episervo_make_textures scenes/textures
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>
#include <visp3/io/vpImageIo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

namespace {

/// A small deterministic generator (64-bit LCG), so the files are identical on every run.
class Lcg {
 public:
  explicit Lcg(std::uint64_t seed) : state_(seed) {}
  double uniform() {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state_ >> 11) * (1.0 / 9007199254740992.0);
  }

 private:
  std::uint64_t state_;
};

unsigned char clampByte(double x) { return static_cast<unsigned char>(std::lround(std::fmin(255.0, std::fmax(0.0, x)))); }

/// Red bricks in running bond with grey mortar: 4 courses of 2 bricks, 128 x 64 px, tiles seamlessly.
vpImage<vpRGBa> bricks() {
  Lcg rng(1);
  vpImage<vpRGBa> I(64, 128);
  double tone[8][3];
  for (auto& t : tone) t[0] = 0.55 + 0.25 * rng.uniform(), t[1] = 0.2 + 0.1 * rng.uniform(), t[2] = 0.15 + 0.08 * rng.uniform();
  double grain[16][32];  // one value per 4 x 4 px block, 3 levels: compresses well
  for (auto& row : grain) for (double& g : row) g = 0.93 + 0.05 * std::floor(3.0 * rng.uniform());
  for (unsigned int i = 0; i < 64; ++i) {
    const unsigned int course = i / 16;
    for (unsigned int j = 0; j < 128; ++j) {
      const unsigned int jj = (j + (course % 2) * 32) % 128;
      const bool mortar = (i % 16) < 2 || (jj % 64) < 2;
      const double n = grain[i / 4][j / 4];
      if (mortar) {
        const unsigned char g = clampByte(180 * n);
        I[i][j] = vpRGBa(g, g, g);
      } else {
        const double* t = tone[course * 2 + jj / 64];
        I[i][j] = vpRGBa(clampByte(255 * t[0] * n), clampByte(255 * t[1] * n), clampByte(255 * t[2] * n));
      }
    }
  }
  return I;
}

/// A poster with features at every scale and no symmetry (its orientation can be read):
/// quadrants red (top-left), green (top-right), blue (bottom-left), yellow (bottom-right),
/// each with a dark disc, and a black "L" in the top-left quadrant. 128 x 128 px.
vpImage<vpRGBa> poster() {
  vpImage<vpRGBa> I(128, 128);
  const vpRGBa quad[2][2] = {{vpRGBa(220, 40, 40), vpRGBa(40, 180, 60)}, {vpRGBa(40, 70, 220), vpRGBa(240, 210, 40)}};
  for (unsigned int i = 0; i < 128; ++i) {
    for (unsigned int j = 0; j < 128; ++j) {
      vpRGBa c = quad[i / 64][j / 64];
      const double di = double(i % 64) - 32.0, dj = double(j % 64) - 32.0;
      const double r = 6.0 + 4.0 * (i / 64) + 8.0 * (j / 64);
      if (di * di + dj * dj < r * r) c = vpRGBa(c.R / 4, c.G / 4, c.B / 4);
      if ((j >= 8 && j < 14 && i >= 8 && i < 40) || (i >= 34 && i < 40 && j >= 8 && j < 30)) c = vpRGBa(0, 0, 0);
      if (i < 2 || j < 2 || i >= 126 || j >= 126) c = vpRGBa(255, 255, 255);
      I[i][j] = c;
    }
  }
  return I;
}

/// Grey concrete: smoothed value noise, 64 x 64 px, tiles seamlessly.
vpImage<vpRGBa> concrete() {
  Lcg rng(7);
  double grid[8][8];
  for (auto& row : grid) for (double& g : row) g = rng.uniform();
  vpImage<vpRGBa> I(64, 64);
  for (unsigned int i = 0; i < 64; ++i) {
    for (unsigned int j = 0; j < 64; ++j) {
      const double y = i / 8.0, x = j / 8.0;
      const int y0 = int(y), x0 = int(x);
      const double fy = y - y0, fx = x - x0;
      auto g = [&](int a, int b) { return grid[a % 8][b % 8]; };
      const double v = (1 - fy) * ((1 - fx) * g(y0, x0) + fx * g(y0, x0 + 1)) + fy * ((1 - fx) * g(y0 + 1, x0) + fx * g(y0 + 1, x0 + 1));
      const unsigned char c = clampByte(120 + 60 * v + 4 * std::floor(3.0 * rng.uniform()));
      I[i][j] = vpRGBa(c, c, clampByte(c * 1.03));
    }
  }
  return I;
}

/// "Dead leaves" for the feature detectors (scenes/textures/leaves_*.png): \p count opaque discs and
/// rectangles of random colours painted one over the other, their sizes spread over scales (radius
/// r_min (r_max / r_min)^u, u uniform: as many of each octave), so that corners and blobs are found at
/// every distance and no two places of an image, nor two images (their own seeds), look alike.
vpImage<vpRGBa> leaves(std::uint64_t seed, unsigned int width, unsigned int height, int count) {
  Lcg rng(seed * 7919 + 13);
  vpImage<vpRGBa> I(height, width);
  const double base = 60 + 120 * rng.uniform();
  for (unsigned int i = 0; i < height; ++i)
    for (unsigned int j = 0; j < width; ++j) I[i][j] = vpRGBa(clampByte(base), clampByte(base), clampByte(base));
  const double r_min = 2.0, r_max = 0.25 * std::fmin(width, height);
  struct Leaf {
    double r, cx, cy, aspect;
    bool disc;
    vpRGBa c;
  };
  std::vector<Leaf> all;
  for (int k = 0; k < count; ++k) {
    Leaf f;
    f.r = r_min * std::pow(r_max / r_min, rng.uniform());
    f.cx = width * rng.uniform(), f.cy = height * rng.uniform();
    f.aspect = 0.5 + rng.uniform();
    f.disc = rng.uniform() < 0.5;
    f.c = vpRGBa(clampByte(255 * rng.uniform()), clampByte(255 * rng.uniform()), clampByte(255 * rng.uniform()));
    all.push_back(f);
  }
  // Large first: the small ones stay visible on top (detail at every scale).
  std::stable_sort(all.begin(), all.end(), [](const Leaf& a, const Leaf& b) { return a.r > b.r; });
  for (const Leaf& f : all) {
    const double r = f.r, cx = f.cx, cy = f.cy, aspect = f.aspect;
    const int i0 = std::max(0, int(cy - r * aspect) - 1), i1 = std::min(int(height) - 1, int(cy + r * aspect) + 1);
    const int j0 = std::max(0, int(cx - r) - 1), j1 = std::min(int(width) - 1, int(cx + r) + 1);
    for (int i = i0; i <= i1; ++i) {
      for (int j = j0; j <= j1; ++j) {
        const double dx = (j - cx) / r, dy = (i - cy) / (r * aspect);
        if (f.disc ? dx * dx + dy * dy <= 1.0 : (std::fabs(dx) <= 1.0 && std::fabs(dy) <= 1.0)) I[i][j] = f.c;
      }
    }
  }
  return I;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " OUTPUT_DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  vpImageIo::write(bricks(), dir + "/bricks.png");
  vpImageIo::write(poster(), dir + "/poster.png");
  vpImageIo::write(concrete(), dir + "/concrete.png");
  // The textured room (scenes/room_textured.yaml, src/scripts/gen-textured-room.py): one image per surface.
  // Walls 512 x 128 (24 m and 17 m by 5 m), posters 192 x 128 (3 m by 2 m), box faces 128 x 128, six floor
  // quads 256 x 256 (8 m by 15 m: the ground would tile one image every cell_m, a repetitive floor).
  struct Leaves {
    const char* name;
    unsigned int w, h;
    int count;
  };
  const Leaves files[] = {{"wall_back", 512, 128, 700}, {"wall_left", 512, 128, 700}, {"wall_right", 512, 128, 700}};
  std::uint64_t seed = 1;
  for (const Leaves& f : files) vpImageIo::write(leaves(seed++, f.w, f.h, f.count), dir + "/leaves_" + f.name + ".png");
  for (int q = 1; q <= 6; ++q)
    vpImageIo::write(leaves(seed++, 256, 256, 600), dir + "/leaves_floor" + std::to_string(q) + ".png");
  for (int p = 1; p <= 5; ++p)
    vpImageIo::write(leaves(seed++, 192, 128, 350), dir + "/leaves_poster" + std::to_string(p) + ".png");
  for (int b = 1; b <= 7; ++b) {
    for (const char* face : {"a", "b"})  // a: the faces towards -z and +z, b: the two others (never seen together)
      vpImageIo::write(leaves(seed++, 128, 128, 250), dir + "/leaves_box" + std::to_string(b) + face + ".png");
  }
  return 0;
}
