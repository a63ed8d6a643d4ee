// libFuzzer target: the scan-folder readers on a folder the input describes, as a hostile or
// damaged folder could be. read_scan_folder() (what `reconstruct` reads) and
// ScanFolder::open_for_resume() (what `scan --resume` reads and repairs) may refuse it only with
// an exception derived from std::exception; a crash, a hang, a leak or a sanitizer report is a
// finding, and so is a resume that a second resume of the same folder does not agree with.
//
// The input: its first byte chooses the folder's files beside the two texts (below); the rest
// is scan.json's text up to the first NUL byte and journal.jsonl's text after it (no NUL byte:
// no journal.jsonl). images/0000.jpg is a valid 1x1 JPEG, so that records can name a real file.
//
//   first byte & 7:  images/0001.jpg is  0 absent, 1 the same JPEG, 2 a link to /dev/zero,
//                    3 a link to a JPEG outside the folder, 4 the JPEG cut short, 5 a relative
//                    link to 0000.jpg, 6 a FIFO, 7 absent but images/0001.jpg.tmp holds the JPEG
//                    (a crash inside commit())
//   first byte & 8:  background.jpg is the JPEG
//   first byte & 16: a stray images/0002.jpg.tmp
//   first byte & 32: images/0000.jpg is absent
//
// Each run gets a fresh folder from mkdtemp ($TMPDIR, else /tmp), removed afterwards.
#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include "scanfolder/scan_input.h"
#include "scanfolder/scan_writer.h"

namespace {
namespace fs = std::filesystem;

// A 1x1 grey baseline JPEG (OpenCV, quality 50): SHA-256
// 78a51c52af0814a85780364ba2f470064d325ba3f121ee1ee775b6086e83fd23, as the seeds' journals say.
const unsigned char kJpeg[] = {
    0xff, 0xd8, 0xff, 0xe0, 0x00, 0x10, 0x4a, 0x46, 0x49, 0x46, 0x00, 0x01, 0x01, 0x00, 0x00, 0x01,
    0x00, 0x01, 0x00, 0x00, 0xff, 0xdb, 0x00, 0x43, 0x00, 0x10, 0x0b, 0x0c, 0x0e, 0x0c, 0x0a, 0x10,
    0x0e, 0x0d, 0x0e, 0x12, 0x11, 0x10, 0x13, 0x18, 0x28, 0x1a, 0x18, 0x16, 0x16, 0x18, 0x31, 0x23,
    0x25, 0x1d, 0x28, 0x3a, 0x33, 0x3d, 0x3c, 0x39, 0x33, 0x38, 0x37, 0x40, 0x48, 0x5c, 0x4e, 0x40,
    0x44, 0x57, 0x45, 0x37, 0x38, 0x50, 0x6d, 0x51, 0x57, 0x5f, 0x62, 0x67, 0x68, 0x67, 0x3e, 0x4d,
    0x71, 0x79, 0x70, 0x64, 0x78, 0x5c, 0x65, 0x67, 0x63, 0xff, 0xc0, 0x00, 0x0b, 0x08, 0x00, 0x01,
    0x00, 0x01, 0x01, 0x01, 0x11, 0x00, 0xff, 0xc4, 0x00, 0x14, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xff, 0xc4, 0x00, 0x14,
    0x10, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0xff, 0xda, 0x00, 0x08, 0x01, 0x01, 0x00, 0x00, 0x3f, 0x00, 0x3f, 0xff, 0xd9};

const std::string_view kJpegBytes(reinterpret_cast<const char*>(kJpeg), sizeof kJpeg);

void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "scan_folder_fuzz: %s\n", what);
    abort();
  }
}

void write_file(const fs::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  require(static_cast<bool>(out), "cannot write a file of the test folder");
}

void make_link(const fs::path& target, const fs::path& path) {
  std::error_code error;
  fs::create_symlink(target, path, error);
  require(!error, "cannot create a link in the test folder");
}

// mkdtemp's folder, removed with everything in it (links, not their targets) when it goes.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    const char* tmpdir = std::getenv("TMPDIR");
    std::string name =
        std::string(tmpdir && *tmpdir ? tmpdir : "/tmp") + "/scan_folder_fuzz.XXXXXX";
    require(::mkdtemp(name.data()) != nullptr, "mkdtemp failed");
    path_ = name;
  }
  ~TemporaryFolder() {
    std::error_code error;
    fs::remove_all(path_, error);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void make_folder(const fs::path& outer, const fs::path& dir, uint8_t choice,
                 std::string_view manifest, const std::string_view* journal) {
  fs::create_directories(dir / "images");
  write_file(outer / "outside.jpg", kJpegBytes);
  write_file(dir / "scan.json", manifest);
  if (journal != nullptr) write_file(dir / "journal.jsonl", *journal);
  if ((choice & 32) == 0) write_file(dir / "images/0000.jpg", kJpegBytes);
  const fs::path second = dir / "images/0001.jpg";
  switch (choice & 7) {
    case 1:
      write_file(second, kJpegBytes);
      break;
    case 2:
      make_link("/dev/zero", second);
      break;
    case 3:
      make_link(outer / "outside.jpg", second);
      break;
    case 4:
      write_file(second, kJpegBytes.substr(0, kJpegBytes.size() - 2));
      break;
    case 5:
      make_link("0000.jpg", second);
      break;
    case 6:
      require(::mkfifo(second.c_str(), 0600) == 0, "mkfifo failed");
      break;
    case 7:
      write_file(dir / "images/0001.jpg.tmp", kJpegBytes);
      break;
    default:
      break;
  }
  if (choice & 8) write_file(dir / "background.jpg", kJpegBytes);
  if (choice & 16) write_file(dir / "images/0002.jpg.tmp", kJpegBytes);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const uint8_t choice = data[0];
  const std::string_view rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  const size_t nul = rest.find('\0');
  const std::string_view manifest = rest.substr(0, nul);
  const std::string_view journal = nul == std::string_view::npos ? "" : rest.substr(nul + 1);

  const TemporaryFolder outer;
  const fs::path dir = outer.path() / "scan";
  make_folder(outer.path(), dir, choice, manifest,
              nul == std::string_view::npos ? nullptr : &journal);

  try {
    const scanfolder::ScanInput input = scanfolder::read_scan_folder(dir);
    require(!input.shots.empty(), "read_scan_folder returned no shots");
  } catch (const std::exception&) {
  }

  size_t resumed = 0;
  try {
    resumed = scanfolder::ScanFolder::open_for_resume(dir).shots().size();
  } catch (const std::exception&) {
    return 0;
  }
  // The first resume repaired the folder (torn line dropped, commit finished, .tmp removed): a
  // second one finds nothing to repair and the same shots.
  size_t again = 0;
  try {
    again = scanfolder::ScanFolder::open_for_resume(dir).shots().size();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "second resume: %s\n", e.what());
    require(false, "a folder resumed once cannot be resumed again");
  }
  require(again == resumed, "a second resume keeps a different number of shots");
  return 0;
}
