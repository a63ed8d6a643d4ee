// A scan folder edited by someone hostile or broken by accident, read by both readers: the
// reconstruction's (read_scan_folder) and the resume's (open_for_resume). Each journal path must
// stay inside the folder and name a regular, whole file; the folder must agree with itself.
#include <gtest/gtest.h>

#include <fstream>

#include "fake_turntable.h"
#include "scanfolder/records.h"
#include "scanfolder/scan_input.h"
#include "scanfolder/scan_writer.h"
#include "test_files.h"

namespace {
namespace fs = std::filesystem;
using scan_test::read_text;

// A scan of 3 planned shots with 2 taken.
fs::path two_shot_scan(const std::string& name) {
  const fs::path dir = scan_test::fresh_dir("hostile", name);
  scanfolder::ScanManifest m;
  m.images = 3;
  m.camera = "fake camera";
  scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(dir, m);
  for (int i = 0; i < 2; ++i) {
    scanfolder::ShotRecord r;
    r.index = i;
    r.commanded_deg = m.commanded_deg(i);
    folder.commit(r, fakes::platter_image(r.commanded_deg), ".jpg");
  }
  return dir;
}

// The journal with `from` replaced by `to` in every line.
void edit_journal(const fs::path& dir, const std::string& from, const std::string& to) {
  std::string journal = read_text(dir / "journal.jsonl");
  for (size_t at = journal.find(from); at != std::string::npos; at = journal.find(from, at)) {
    journal.replace(at, from.size(), to);
    at += to.size();
  }
  std::ofstream(dir / "journal.jsonl", std::ios::trunc) << journal;
}

// Both readers refuse the folder with a message containing `expect`.
void expect_both_refuse(const fs::path& dir, const std::string& expect) {
  for (int reader = 0; reader < 2; ++reader) {
    try {
      if (reader == 0) scanfolder::read_scan_folder(dir);
      if (reader == 1) scanfolder::ScanFolder::open_for_resume(dir);
      ADD_FAILURE() << (reader == 0 ? "reconstruct" : "resume") << " accepted " << dir;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos)
          << (reader == 0 ? "reconstruct: " : "resume: ") << e.what();
    }
  }
}

TEST(HostileScanFolder, JournalPathsOutsideTheFolderAreRefused) {
  const fs::path outside = fs::path(testing::TempDir()) / "hostile_outside.jpg";
  std::ofstream(outside) << "\xFF\xD8 secret \xFF\xD9";
  for (const std::string& file : {std::string("../hostile_outside.jpg"), outside.string(),
                                  std::string("images/../../hostile_outside.jpg")}) {
    const fs::path dir = two_shot_scan("outside");
    edit_journal(dir, "images/0001.jpg", file);
    for (int reader = 0; reader < 2; ++reader) {
      EXPECT_THROW(reader == 0 ? (void)scanfolder::read_scan_folder(dir)
                               : (void)scanfolder::ScanFolder::open_for_resume(dir),
                   std::runtime_error)
          << file;
    }
  }
}

TEST(HostileScanFolder, LinksOutAndDevicesAreRefused) {
  const fs::path dir = two_shot_scan("links");
  fs::remove(dir / "images/0001.jpg");
  fs::create_symlink("/dev/zero", dir / "images/0001.jpg");
  expect_both_refuse(dir, "leads outside the scan folder");
  fs::remove(dir / "images/0001.jpg");
  fs::create_directory(dir / "images/0001.jpg");
  expect_both_refuse(dir, "is not a regular file");
}

TEST(HostileScanFolder, ATruncatedJpegIsNamed) {
  const fs::path dir = two_shot_scan("truncated");
  const std::string image = read_text(dir / "images/0001.jpg");
  std::ofstream(dir / "images/0001.jpg", std::ios::trunc) << image.substr(0, image.size() / 2);
  expect_both_refuse(dir, "0001.jpg: truncated JPEG");
}

TEST(HostileScanFolder, TwoRecordsNamingOneImageAreRefused) {
  const fs::path dir = two_shot_scan("duplicate");
  edit_journal(dir, "images/0001.jpg", "images/0000.jpg");
  expect_both_refuse(dir, "0000.jpg");
}

TEST(HostileScanFolder, MoreRecordsThanScanJsonDeclaresAreRefused) {
  const fs::path dir = two_shot_scan("too_many");
  scanfolder::ScanManifest m = scanfolder::read_manifest(dir);
  m.images = 1;
  scanfolder::write_file_atomically(dir / "scan.json",
                                    scanfolder::manifest_to_json(m).dump(2) + "\n");
  expect_both_refuse(dir, "1 image");
}

TEST(HostileScanFolder, DeeplyNestedJsonIsRefusedNotRecursedInto) {
  const fs::path dir = two_shot_scan("nested");
  std::string deep = "{\"index\": 2, \"x\": ";
  for (int i = 0; i < 100000; ++i) deep += '[';
  std::ofstream(dir / "journal.jsonl", std::ios::app) << deep << "\n{}\n";
  expect_both_refuse(dir, "nested deeper than 64");
  std::string scan_json = "{\"format\": 2, \"images\": 3, \"x\": ";
  for (int i = 0; i < 100000; ++i) scan_json += "{\"a\":";
  std::ofstream(dir / "scan.json", std::ios::trunc) << scan_json;
  expect_both_refuse(dir, "nested deeper than 64");
}

}  // namespace
