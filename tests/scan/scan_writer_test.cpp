#include "scanfolder/scan_writer.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "fake_turntable.h"
#include "scanfolder/scan_input.h"
#include "test_files.h"

namespace {
namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  return scan_test::fresh_dir("scan_writer", name);
}

using scan_test::read_text;

scanfolder::ScanManifest manifest(int images) {
  scanfolder::ScanManifest m;
  m.images = images;
  m.start_deg = 10;
  m.camera = "fake camera";
  return m;
}

void commit_shot(scanfolder::ScanFolder& folder, double sharpness = 100) {
  scanfolder::ShotRecord r;
  r.index = folder.next_index();
  r.commanded_deg = folder.manifest().commanded_deg(r.index);
  r.reported_deg = r.commanded_deg;
  r.sharpness = sharpness;
  folder.commit(r, fakes::platter_image(r.commanded_deg), ".jpg");
}

TEST(ScanWriter, WritesAFolderTheReconstructionReads) {
  const fs::path dir = fresh_dir("complete");
  scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(dir, manifest(4));
  for (int i = 0; i < 4; ++i) commit_shot(folder);
  EXPECT_TRUE(folder.complete());
  const scanfolder::ScanInput input = scanfolder::read_scan_folder(dir);
  ASSERT_EQ(input.shots.size(), 4u);
  EXPECT_EQ(input.shots[2].name, "images/0002.jpg");
  EXPECT_DOUBLE_EQ(*input.shots[2].commanded_deg, 10 + 180);
  EXPECT_DOUBLE_EQ(*input.shots[3].reported_deg, 10 + 270);
  EXPECT_FALSE(input.camera) << "intrinsics unknown: null";
  for (const fs::directory_entry& e : fs::directory_iterator(dir / "images")) {
    EXPECT_NE(e.path().extension(), ".tmp") << "no temporary file may stay behind";
  }
  const std::string image = read_text(dir / "images/0001.jpg");
  EXPECT_EQ(folder.shots()[1].sha256, scanfolder::sha256_hex(image.data(), image.size()));
}

TEST(ScanWriter, Sha256MatchesTheStandardVector) {
  EXPECT_EQ(scanfolder::sha256_hex("abc", 3),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(ScanWriter, RefusesToOverwriteAFolder) {
  const fs::path dir = fresh_dir("exists");
  scanfolder::ScanFolder::create(dir, manifest(2));
  try {
    scanfolder::ScanFolder::create(dir, manifest(2));
    FAIL() << "an existing scan must never be overwritten";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos);
  }
}

TEST(ScanWriter, ResumeContinuesAtTheFirstMissingShot) {
  const fs::path dir = fresh_dir("resume");
  {
    scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(dir, manifest(5));
    commit_shot(folder);
    commit_shot(folder);
  }
  // A crash: a half-written temporary image, an image renamed without its record, a torn line.
  std::ofstream(dir / "images/0002.jpg.tmp") << "half";
  std::ofstream(dir / "images/0002.jpg") << "renamed, never journalled";
  std::ofstream(dir / "journal.jsonl", std::ios::app) << "{\"index\": 2, \"fi";
  scanfolder::ScanFolder folder = scanfolder::ScanFolder::open_for_resume(dir);
  EXPECT_EQ(folder.next_index(), 2);
  EXPECT_FALSE(fs::exists(dir / "images/0002.jpg.tmp"));
  EXPECT_EQ(folder.manifest().images, 5);
  EXPECT_DOUBLE_EQ(folder.manifest().start_deg, 10);
  while (!folder.complete()) commit_shot(folder);
  const scanfolder::ScanInput input = scanfolder::read_scan_folder(dir);
  ASSERT_EQ(input.shots.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(input.shots[static_cast<size_t>(i)].index, i);
  EXPECT_EQ(scanfolder::ScanFolder::open_for_resume(dir).next_index(), 5);
}

TEST(ScanWriter, ResumeRefusesAChangedImage) {
  const fs::path dir = fresh_dir("tampered");
  {
    scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(dir, manifest(3));
    commit_shot(folder);
  }
  std::ofstream(dir / "images/0000.jpg") << "edited";
  EXPECT_THROW(scanfolder::ScanFolder::open_for_resume(dir), std::runtime_error);
}

TEST(ScanWriter, ResumeRefusesABrokenJournalLineInTheMiddle) {
  const fs::path dir = fresh_dir("broken");
  {
    scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(dir, manifest(3));
    commit_shot(folder);
  }
  const std::string journal = read_text(dir / "journal.jsonl");
  std::ofstream(dir / "journal.jsonl") << "garbage\n" << journal;
  try {
    scanfolder::ScanFolder::open_for_resume(dir);
    FAIL() << "a damaged record that is not the last must be reported";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("journal.jsonl line 1"), std::string::npos) << e.what();
  }
}

TEST(ScanWriter, AtomicWriteReplacesWholeFiles) {
  const fs::path dir = fresh_dir("atomic");
  fs::create_directories(dir);
  scanfolder::write_file_atomically(dir / "a.txt", "first");
  scanfolder::write_file_atomically(dir / "a.txt", "second");
  EXPECT_EQ(read_text(dir / "a.txt"), "second");
  EXPECT_FALSE(fs::exists(dir / "a.txt.tmp"));
  EXPECT_THROW(scanfolder::write_file_atomically(dir / "missing/a.txt", "x"), std::runtime_error);
}

TEST(ScanWriter, ADroppedStagedImageLeavesNothing) {
  const fs::path dir = fresh_dir("dropped");
  scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(dir, manifest(2));
  { scanfolder::StagedImage rejected = folder.stage(fakes::platter_image(0), ".jpg"); }
  EXPECT_TRUE(fs::is_empty(dir / "images")) << "a rejected shot's file is removed";
  scanfolder::StagedImage kept = folder.stage(fakes::platter_image(1), ".jpg");
  scanfolder::ShotRecord record;
  folder.commit(record, std::move(kept));
  EXPECT_TRUE(fs::exists(dir / "images/0000.jpg"));
  EXPECT_FALSE(fs::exists(dir / "images/0000.jpg.tmp"));
  EXPECT_EQ(scanfolder::ScanFolder::open_for_resume(dir).next_index(), 1);
}

TEST(ScanWriter, ResumeFinishesACommitCutShortBeforeTheRename) {
  const fs::path dir = fresh_dir("cut_before_rename");
  {
    scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(dir, manifest(3));
    commit_shot(folder);
    commit_shot(folder);
  }
  // The journal record reached the disk, the rename did not.
  fs::rename(dir / "images/0001.jpg", dir / "images/0001.jpg.tmp");
  scanfolder::ScanFolder folder = scanfolder::ScanFolder::open_for_resume(dir);
  EXPECT_EQ(folder.next_index(), 2);
  EXPECT_TRUE(fs::exists(dir / "images/0001.jpg"));
  EXPECT_FALSE(fs::exists(dir / "images/0001.jpg.tmp"));
}

TEST(ScanWriter, ResumeDropsALastRecordWhoseImageNeverArrived) {
  const fs::path dir = fresh_dir("image_lost");
  {
    scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(dir, manifest(3));
    commit_shot(folder);
    commit_shot(folder);
  }
  fs::rename(dir / "images/0001.jpg", dir / "images/0001.jpg.tmp");
  std::ofstream(dir / "images/0001.jpg.tmp", std::ios::app) << "torn";  // not the recorded bytes
  scanfolder::ScanFolder folder = scanfolder::ScanFolder::open_for_resume(dir);
  EXPECT_EQ(folder.next_index(), 1) << "shot 1 is taken again";
  EXPECT_FALSE(fs::exists(dir / "images/0001.jpg.tmp"));
  EXPECT_EQ(scanfolder::ScanFolder::open_for_resume(dir).next_index(), 1) << "the journal was cut";
}

TEST(ScanWriter, ResumeRefusesAMissingEarlierImage) {
  const fs::path dir = fresh_dir("earlier_lost");
  {
    scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(dir, manifest(3));
    commit_shot(folder);
    commit_shot(folder);
  }
  fs::remove(dir / "images/0000.jpg");
  EXPECT_THROW(scanfolder::ScanFolder::open_for_resume(dir), std::runtime_error)
      << "only the last record can be a commit cut short";
}

}  // namespace
