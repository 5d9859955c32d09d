// The renderer's parts that need no OpenGL: the colour map and palettes, the cameras and their framing,
// the choice of frames for requested times, the unit sphere, the text overlay and the PNG round trip.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "render/frames/camera.h"
#include "render/frames/colour_map.h"
#include "render/frames/frame_selection.h"
#include "render/frames/png_reader.h"
#include "render/frames/png_writer.h"
#include "render/frames/render_job.h"
#include "render/frames/unit_sphere.h"
#include "render/render_error.h"
#include "render/text/text_overlay.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

void expect_rgb(const Rgb& c, double r, double g, double b) {
  EXPECT_DOUBLE_EQ(c.r, r);
  EXPECT_DOUBLE_EQ(c.g, g);
  EXPECT_DOUBLE_EQ(c.b, b);
}

TEST(RenderColourMap, EdemLikeStopsFromBlueToRed) {
  expect_rgb(speed_map(0.0), 0, 0, 1);   // slow: blue
  expect_rgb(speed_map(0.25), 0, 1, 1);  // cyan
  expect_rgb(speed_map(0.5), 0, 1, 0);   // green
  expect_rgb(speed_map(0.75), 1, 1, 0);  // yellow
  expect_rgb(speed_map(1.0), 1, 0, 0);   // fast: red
  expect_rgb(speed_map(-3.0), 0, 0, 1);  // clamped
  expect_rgb(speed_map(7.0), 1, 0, 0);
  expect_rgb(speed_map(1.0, 0.0, 2.0), 0, 1, 0);  // 1 m/s in 0..2 m/s: the middle
  expect_rgb(speed_map(0.125), 0, 0.5, 1);
}

TEST(RenderColourMap, CategoricalPaletteRepeatsAfterTen) {
  for (std::size_t k = 0; k < 10; ++k)
    for (std::size_t j = 0; j < k; ++j) {
      const Rgb a = categorical(k), b = categorical(j);
      EXPECT_GT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 0.1) << k << " vs " << j;
    }
  expect_rgb(categorical(10), categorical(0).r, categorical(0).g, categorical(0).b);
  const Rgb a = id_colour(7), b = id_colour(7);
  expect_rgb(a, b.r, b.g, b.b);
  EXPECT_EQ(parse_colour_by("shape"), ColourBy::kShape);
  EXPECT_THROW(parse_colour_by("mass"), RenderError);
}

TEST(RenderCamera, PresetsFrameTheWholeBox) {
  const Eigen::AlignedBox3d box(Vec3(-0.8, -0.2, 0.0), Vec3(0.3, 0.2, 1.2));
  const int w = 1280, h = 720;
  for (const std::string name : {"main", "side", "left"})
    for (const bool ortho : {false, true}) {
      const Camera c = framed_camera(parse_view(name), box, double(w) / h, ortho);
      const ClipRange clip = clip_range(c, box);
      double x_lo = w, x_hi = 0, y_lo = h, y_hi = 0;
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector2d p = project_to_pixel(c, clip, w, h, box.corner(Eigen::AlignedBox3d::CornerType(k)));
        x_lo = std::min(x_lo, p.x()), x_hi = std::max(x_hi, p.x()), y_lo = std::min(y_lo, p.y()),
        y_hi = std::max(y_hi, p.y());
      }
      SCOPED_TRACE(name + (ortho ? " ortho" : " perspective"));
      EXPECT_GE(x_lo, 0.0);
      EXPECT_LE(x_hi, w);
      EXPECT_GE(y_lo, 0.0);
      EXPECT_LE(y_hi, h);
      // Framed, not lost in the middle: the box spans at least 85 % of one dimension.
      EXPECT_GT(std::max((x_hi - x_lo) / w, (y_hi - y_lo) / h), 0.85);
    }
}

TEST(RenderCamera, MainViewShowsTheChainPlaneWithXRightAndZUp) {
  const Eigen::AlignedBox3d box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const Camera c = framed_camera(View::kMain, box, 1.0);
  const ClipRange clip = clip_range(c, box);
  const Eigen::Vector2d centre = project_to_pixel(c, clip, 100, 100, Vec3::Zero());
  EXPECT_NEAR(centre.x(), 50.0, 1e-9);
  EXPECT_NEAR(centre.y(), 50.0, 1e-9);
  EXPECT_GT(project_to_pixel(c, clip, 100, 100, Vec3(0.5, 0, 0)).x(), 50.0);  // +x to the right
  EXPECT_LT(project_to_pixel(c, clip, 100, 100, Vec3(0, 0, 0.5)).y(), 50.0);  // +z up (rows count down)
  EXPECT_LT(c.eye.y(), -1.0);                                                 // looking along +y
}

TEST(RenderCamera, FreeCameraFromText) {
  const Camera c = parse_camera(" eye=0,-2,0.5 ; target=0,0,0.5; fov=40 ");
  EXPECT_TRUE(c.eye.isApprox(Vec3(0, -2, 0.5)));
  EXPECT_TRUE(c.target.isApprox(Vec3(0, 0, 0.5)));
  EXPECT_DOUBLE_EQ(c.fov, 40.0);
  EXPECT_FALSE(c.orthographic);
  const Camera o = parse_camera("eye=1,0,0;target=0,0,0;up=0,0,1;ortho=0.8");
  EXPECT_TRUE(o.orthographic);
  EXPECT_DOUBLE_EQ(o.ortho_height, 0.8);
  const auto message = [](const std::string& text) {
    try {
      parse_camera(text);
    } catch (const RenderError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message("eye=0,0,1"), HasSubstr("expected at least eye=x,y,z;target=x,y,z"));
  EXPECT_THAT(message("eye=0,0;target=0,0,0"), HasSubstr("eye expects x,y,z (m), got \"0,0\""));
  EXPECT_THAT(message("eye=0,0,1;target=0,0,0;zoom=2"), HasSubstr("unknown field \"zoom\""));
  EXPECT_THAT(message("eye=0,0,1;target=0,0,0"), HasSubstr("up is parallel to the view direction"));
  EXPECT_THAT(message("eye=0,1,1;target=0,0,0;fov=-5"), HasSubstr("fov expects a number > 0"));
}

TEST(RenderFrameSelection, NearestFrameAndFarWarning) {
  std::vector<double> times;
  for (int i = 0; i <= 10; ++i) times.push_back(0.1 * i);
  const std::vector<FrameChoice> c = choose_frames(times, 0.1, {0.33, 0.0, 1.04, 0.25});
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].index, 3u);
  EXPECT_FALSE(c[0].far);
  EXPECT_EQ(c[1].index, 0u);
  EXPECT_EQ(c[2].index, 10u);  // past the end by less than half an interval: the last frame
  EXPECT_FALSE(c[2].far);
  EXPECT_EQ(c[3].index, 2u);                                      // a tie takes the earlier frame
  EXPECT_EQ(choose_frames(times, 0.1, {}).size(), times.size());  // nothing asked: every frame

  // A gap (frames missing between 0.1 and 0.5 s): the nearest is far.
  const std::vector<FrameChoice> gap = choose_frames({0.0, 0.1, 0.5}, 0.1, {0.28});
  EXPECT_EQ(gap[0].index, 1u);
  EXPECT_TRUE(gap[0].far);

  try {
    choose_frames(times, 0.1, {1.06});
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("t = 1.06 s is outside the run: its frames span 0 to 1 s"));
  }
  EXPECT_THROW(choose_frames(times, 0.1, {-0.1}), RenderError);
  EXPECT_EQ(fig9_times(), (std::vector<double>{1, 3, 6, 9, 12, 15}));
}

TEST(RenderUnitSphere, UnitVerticesAndOutwardTriangles) {
  const UnitSphere s = unit_sphere(2);
  EXPECT_EQ(s.triangles.size(), 320u);
  EXPECT_EQ(s.vertices.size(), 162u);  // Euler: V = F / 2 + 2
  for (const Vec3& v : s.vertices) EXPECT_NEAR(v.norm(), 1.0, 1e-12);
  for (const auto& t : s.triangles) {
    const Vec3 &a = s.vertices[std::size_t(t[0])], &b = s.vertices[std::size_t(t[1])],
               &c = s.vertices[std::size_t(t[2])];
    EXPECT_GT((b - a).cross(c - a).dot(a + b + c), 0.0);
  }
}

TEST(RenderOverlay, LabelsAndTextPixels) {
  EXPECT_EQ(time_label(3.0), "t = 3.00 s");
  EXPECT_EQ(time_label(14.996), "t = 15.00 s");
  EXPECT_EQ(bar_label(2.0, 0.0, 2.0), "2.00");
  EXPECT_EQ(bar_label(0.05, 0.0, 0.05), "0.0500");
  EXPECT_EQ(frame_file_name(1.0), "frame_t01.000s.png");
  EXPECT_EQ(frame_file_name(14.9999), "frame_t15.000s.png");

  Image image(60, 20);
  std::fill(image.rgba.begin(), image.rgba.end(), std::uint8_t(255));
  draw_text(image, 2, 3, "t = 1", Rgb{0, 0, 0}, 1);
  int dark = 0;  // pixels inked more than half (the glyphs are anti-aliased)
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.rgba[image.at(x, y)] < 128) {
        ++dark;
        EXPECT_TRUE(x >= 2 && x < 2 + text_width("t = 1", 1) && y >= 3 && y < 3 + text_height(1)) << x << "," << y;
      }
  EXPECT_GT(dark, 15);
}

TEST(RenderOverlay, TheTypefaceTellsGFromNine) {  // the 5 x 7 bitmap font it replaced drew them alike
  const auto drawn = [](const std::string& text) {
    Image image(20, 20);
    std::fill(image.rgba.begin(), image.rgba.end(), std::uint8_t(255));
    draw_text(image, 2, 2, text, Rgb{0, 0, 0}, 1);
    return image.rgba;
  };
  const auto g = drawn("g"), nine = drawn("9");
  int differing = 0;
  for (std::size_t i = 0; i < g.size(); i += 4) differing += std::abs(int(g[i]) - int(nine[i])) > 128 ? 1 : 0;
  EXPECT_GT(differing, 5);
  EXPECT_NE(font_path().find("DejaVuSans.ttf"), std::string::npos);
}

TEST(RenderOverlay, ColourBarRunsFromBlueAtTheBottomToRedAtTheTop) {
  Image image(640, 480);
  std::fill(image.rgba.begin(), image.rgba.end(), std::uint8_t(255));
  Overlay o;
  o.colour_bar = true;
  o.lo = 0.0;
  o.hi = 2.0;
  draw_overlay(image, o);
  // Down the column through the bar (the right quarter of the image), the first saturated pixel is red
  // and the last blue.
  int red_row = -1, blue_row = -1;
  for (int x = image.width * 3 / 4; x < image.width && (red_row < 0 || blue_row < 0); ++x)
    for (int y = 0; y < image.height; ++y) {
      const std::uint8_t* p = &image.rgba[image.at(x, y)];
      if (p[0] == 255 && p[1] == 0 && p[2] == 0 && red_row < 0) red_row = y;
      if (p[0] == 0 && p[1] == 0 && p[2] == 255) blue_row = y;
    }
  ASSERT_GE(red_row, 0);
  ASSERT_GE(blue_row, 0);
  EXPECT_LT(red_row, blue_row);
}

TEST(RenderPng, RoundTripAndNoHalfFileOnFailure) {
  const std::filesystem::path dir = temp_dir();
  Image image(7, 5);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = std::uint8_t(i % 4 == 3 ? 255 : (37 * i) % 256);
  const std::string path = (dir / "a.png").string();
  write_png(path, image);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgba, image.rgba);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);

  const std::string missing = (dir / "no_such_folder" / "b.png").string();
  try {
    write_png(missing, image);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot write " + missing));
  }
  EXPECT_THROW(read_png((dir / "none.png").string()), RenderError);
}

}  // namespace
}  // namespace spudsim
