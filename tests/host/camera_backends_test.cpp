#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <thread>

#include "camera/folder_camera.h"
#include "camera/gpio_shutter_camera.h"
#include "camera/opencv_camera.h"
#include "camera/tethered_camera.h"

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("scanner_camera_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(FolderCamera, ReturnsEveryImageUnchangedInNameOrderThenStops) {
  const fs::path dir = fresh_dir("folder");
  write_bytes(dir / "b.png", "second");
  write_bytes(dir / "a.jpg", "first");
  write_bytes(dir / "notes.txt", "not an image");
  camera::FolderCamera cam(dir);
  EXPECT_EQ(cam.remaining(), 2u);
  const camera::Frame first = cam.capture();
  EXPECT_EQ(std::string(first.encoded.begin(), first.encoded.end()), "first");
  EXPECT_EQ(first.extension, ".jpg");
  EXPECT_EQ(cam.capture().extension, ".png");
  EXPECT_THROW(cam.capture(), camera::CameraError);
  EXPECT_THROW(camera::FolderCamera(fresh_dir("empty")), camera::CameraError);
}

class ImageSequence : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir("sequence");
    for (int i = 0; i < 6; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%03d.png", i);
      cv::imwrite((dir_ / name).string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(40 * i)));
    }
  }
  std::string pattern() const { return (dir_ / "frame_%03d.png").string(); }
  static double brightness(const camera::Frame& frame) {
    const cv::Mat image = cv::imdecode(frame.encoded, cv::IMREAD_GRAYSCALE);
    return image.empty() ? -1 : cv::mean(image)[0];
  }
  fs::path dir_;
};

TEST_F(ImageSequence, OpenCvCameraReturnsSuccessiveFramesAsJpeg) {
  camera::OpenCvCamera cam(pattern());
  EXPECT_NEAR(brightness(cam.capture()), 0, 2);
  const camera::Frame second = cam.capture();
  EXPECT_NEAR(brightness(second), 40, 2);
  EXPECT_EQ(second.metadata.at("width"), "64");
  ASSERT_GE(second.encoded.size(), 2u);
  EXPECT_EQ(second.encoded[0], 0xFF) << "JPEG start-of-image marker";
  EXPECT_EQ(second.encoded[1], 0xD8);
}

TEST_F(ImageSequence, OpenCvCameraDropsBufferedFramesBeforeTheOneItReturns) {
  camera::OpenCvCameraOptions options;
  options.flush_frames = 2;
  camera::OpenCvCamera cam(pattern(), options);
  EXPECT_NEAR(brightness(cam.capture()), 80, 2);
  EXPECT_NEAR(brightness(cam.capture()), 200, 2);
  EXPECT_THROW(cam.capture(), camera::CameraError) << "the sequence has run out";
}

TEST(OpenCvCamera, ReadsAVideoFileFrameByFrame) {
  const fs::path video = fresh_dir("video") / "turn.avi";
  {
    // OpenCV's own MJPEG-in-AVI writer: needs no codec library.
    cv::VideoWriter writer(video.string(), cv::CAP_OPENCV_MJPEG,
                           cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(64, 48));
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 4; ++i)
      writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(30 + 60 * i)));
  }
  camera::OpenCvCamera cam(video.string());
  for (int i = 0; i < 4; ++i) {
    const cv::Mat image = cv::imdecode(cam.capture().encoded, cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(image.empty());
    EXPECT_NEAR(cv::mean(image)[0], 30 + 60 * i, 4) << "frame " << i;
  }
  EXPECT_THROW(cam.capture(), camera::CameraError) << "the video has ended";
}

TEST(OpenCvCamera, UnopenableSourceIsAClearError) {
  try {
    camera::OpenCvCamera cam("/nonexistent/video.avi");
    FAIL();
  } catch (const camera::CameraError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/video.avi"), std::string::npos);
  }
  EXPECT_TRUE(camera::is_live_source("0"));
  EXPECT_TRUE(camera::is_live_source("http://192.0.2.1:8080/video"));
  EXPECT_FALSE(camera::is_live_source("scan.avi"));
}

// A shutter line whose "camera" writes an image into the pickup folder, slowly, after each pulse.
class FakeShutterLine : public camera::OutputLine {
 public:
  FakeShutterLine(fs::path folder, bool camera_answers)
      : folder_(std::move(folder)), answers_(camera_answers) {}
  ~FakeShutterLine() override {
    if (writer_.joinable()) writer_.join();
  }
  void set(bool active) override {
    if (active && !active_) {
      activated_ = std::chrono::steady_clock::now();
      ++pulses;
      if (answers_) {
        writer_ = std::thread([folder = folder_] {
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
          std::ofstream out(folder / "IMG_0001.JPG", std::ios::binary);
          out << "\xFF\xD8 first half " << std::flush;
          std::this_thread::sleep_for(std::chrono::milliseconds(150));
          out << "second half\xFF\xD9";
        });
      }
    }
    if (!active && active_)
      pulse_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - activated_)
              .count();
    active_ = active;
  }
  std::string describe() const override { return "fake line"; }
  bool active() const { return active_; }
  int pulses = 0;
  double pulse_ms = 0;

 private:
  fs::path folder_;
  bool answers_;
  bool active_ = false;
  std::chrono::steady_clock::time_point activated_;
  std::thread writer_;
};

TEST(GpioShutterCamera, PulsesTheLineAndWaitsForTheWholeNewFile) {
  const fs::path dir = fresh_dir("shutter");
  write_bytes(dir / "IMG_0000.JPG", "an older picture");
  auto line = std::make_unique<FakeShutterLine>(dir, true);
  FakeShutterLine* probe = line.get();
  camera::ShutterOptions options;
  options.pulse_ms = 40;
  options.poll_ms = 20;
  options.stable_ms = 60;  // shorter than the writer's pause: only the EOI check waits it out
  camera::GpioShutterCamera cam(std::move(line), dir, options);
  const camera::Frame frame = cam.capture();
  EXPECT_EQ(std::string(frame.encoded.begin(), frame.encoded.end()),
            "\xFF\xD8 first half second half\xFF\xD9");
  EXPECT_EQ(probe->pulses, 1);
  EXPECT_GE(probe->pulse_ms, 40);
  EXPECT_FALSE(probe->active());
}

TEST(GpioShutterCamera, NoImageAfterThePulseTimesOutWithTheLineReleased) {
  const fs::path dir = fresh_dir("shutter_silent");
  auto line = std::make_unique<FakeShutterLine>(dir, false);
  FakeShutterLine* probe = line.get();
  camera::ShutterOptions options;
  options.pulse_ms = 10;
  options.timeout_ms = 150;
  camera::GpioShutterCamera cam(std::move(line), dir, options);
  EXPECT_THROW(cam.capture(), camera::CameraError);
  EXPECT_FALSE(probe->active());
  EXPECT_THROW(camera::open_gpiod_line("no-such-gpiochip", 17, false), camera::CameraError);
}

// libgphoto2 as a script: each capture() call takes the next outcome.
class FakeTether : public camera::Tether {
 public:
  std::vector<int> outcomes;  // 0: a picture; otherwise the GP_ERROR_* code to throw
  int connects = 0;
  int disconnects = 0;
  int captures = 0;
  void connect() override { ++connects; }
  void disconnect() override { ++disconnects; }
  std::string model() override { return "Fake EOS"; }
  std::vector<uint8_t> capture(std::string* name) override {
    const int outcome = outcomes.at(static_cast<size_t>(captures++));
    if (outcome != 0)
      throw camera::TetherError(outcome, "scripted failure " + std::to_string(outcome));
    *name = "IMG_" + std::to_string(captures) + ".CR2";
    return {1, 2, 3};
  }
};

constexpr int kBusy = -110;     // GP_ERROR_CAMERA_BUSY
constexpr int kIo = -7;         // GP_ERROR_IO
constexpr int kNoModel = -105;  // GP_ERROR_MODEL_NOT_FOUND

camera::TetherOptions quick() {
  camera::TetherOptions options;
  options.busy_wait_ms = 1;
  return options;
}

TEST(TetheredCamera, KeepsTheConnectionAndRetriesWhileBusy) {
  auto tether = std::make_unique<FakeTether>();
  FakeTether* fake = tether.get();
  fake->outcomes = {kBusy, kBusy, 0, 0};
  camera::TetheredCamera cam(std::move(tether), quick());
  const camera::Frame frame = cam.capture();
  EXPECT_EQ(frame.extension, ".CR2");
  EXPECT_EQ(frame.encoded.size(), 3u);
  cam.capture();
  EXPECT_EQ(fake->connects, 1) << "the camera connection stays open between shots";
  EXPECT_EQ(fake->captures, 4);
  EXPECT_EQ(cam.describe(), "gphoto2 Fake EOS");
}

TEST(TetheredCamera, ReconnectsOnceAfterAnIoErrorAndGivesUpAfterTwo) {
  auto tether = std::make_unique<FakeTether>();
  FakeTether* fake = tether.get();
  fake->outcomes = {kIo, 0, kIo, kIo, kNoModel};
  camera::TetheredCamera cam(std::move(tether), quick());
  EXPECT_NO_THROW(cam.capture());
  EXPECT_EQ(fake->connects, 2);
  EXPECT_THROW(cam.capture(), camera::TetherError);
  EXPECT_THROW(cam.capture(), camera::TetherError)
      << "errors other than busy and I/O are not retried";
  EXPECT_EQ(fake->captures, 5);
}

}  // namespace
