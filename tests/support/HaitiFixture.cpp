#include "support/HaitiFixture.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "support/TestSupport.hpp"

namespace fs = std::filesystem;

namespace heatcover::test {
namespace {

[[noreturn]] void die(const std::string& what) {
  std::fprintf(stderr, "test fixture: %s\n", what.c_str());
  std::exit(99);
}

// A file the fixture comes from: path, size and modification time.
std::string file_stamp(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) die("cannot stat " + path);
  return path + " " + std::to_string(st.st_size) + " " + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec) + "\n";
}

// An exclusive lock on a file, released by the destructor.
class FileLock {
 public:
  explicit FileLock(const std::string& path) : fd_(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0) die("cannot lock " + path);
  }
  ~FileLock() { ::close(fd_); }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

void make(const HaitiFixture& f, const std::string& work) {
  const RunResult small = run_shell("ogr2ogr -f GeoJSON -where \"split = 'test'\" " + shell_quote(work + "/small.geojson") +
                                    " " + shell_quote(f.labels));
  if (small.exit_code != 0) die("ogr2ogr: " + small.err);
  std::vector<std::string> args = {"classify", f.image, "--labels", f.labels};
  for (const auto& a : haiti_classify_outputs(work)) args.push_back(a);
  const RunResult r = run_heatcover(args);
  if (r.exit_code != 0) die("classify exit " + std::to_string(r.exit_code) + ": " + r.err);
  std::ofstream(work + "/classify.stderr") << r.err;
}

}  // namespace

std::string make_fixture_once(const std::string& name, const std::vector<std::string>& inputs,
                              const std::function<void(const std::string& work)>& make) {
  const std::string dir = std::string(HEATCOVER_FIXTURE_DIR) + "/" + name;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) die("cannot create " + dir + ": " + ec.message());
  std::string stamp = file_stamp(HEATCOVER_BIN);
  for (const auto& in : inputs) stamp += file_stamp(in);
  const std::string stamp_path = dir + "/STAMP";
  FileLock lock(std::string(HEATCOVER_FIXTURE_DIR) + "/" + name + ".lock");
  if (read_file(stamp_path) == stamp) return dir;
  const std::string work = dir + "/.making";
  fs::remove_all(work);
  fs::create_directories(work);
  make(work);
  fs::remove(stamp_path);
  for (const auto& e : fs::directory_iterator(work)) {
    const fs::path to = fs::path(dir) / e.path().filename();
    fs::remove_all(to);
    fs::rename(e.path(), to);
  }
  fs::remove_all(work);
  std::ofstream(stamp_path) << stamp;
  return dir;
}

std::vector<std::string> haiti_classify_outputs(const std::string& dir) {
  return {"-o", dir + "/heat.tif", "--report", dir + "/report.json", "--save-model", dir + "/model.yml",
          "--classes-out", dir + "/classes.geojson", "--probabilities", dir + "/probabilities.tif",
          "--suggest", "30", "--suggest-out", dir + "/todo.gpkg"};
}

const HaitiFixture& haiti() {
  static const HaitiFixture fixture = [] {
    HaitiFixture f;
    const std::string samples = HEATCOVER_SAMPLES;
    f.image = samples + "/haiti/rgbn.tif";
    f.labels = samples + "/haiti/labels.geojson";
    f.launch = samples + "/haiti/launch.geojson";
    f.dir = std::string(HEATCOVER_FIXTURE_DIR) + "/haiti";
    f.small_labels = f.dir + "/small.geojson";
    f.model = f.dir + "/model.yml";
    f.heat = f.dir + "/heat.tif";
    f.report = f.dir + "/report.json";
    f.classes = f.dir + "/classes.geojson";
    f.probabilities = f.dir + "/probabilities.tif";
    f.todo = f.dir + "/todo.gpkg";
    make_fixture_once("haiti", {f.image, f.labels}, [&f](const std::string& work) { make(f, work); });
    f.classify_stderr = read_file(f.dir + "/classify.stderr");
    return f;
  }();
  return fixture;
}

std::vector<std::string> haiti_run_args(const std::string& dir) {
  const HaitiFixture& f = haiti();
  return {"run", f.image, "--model", f.model, "--launch-file", f.launch, "--endurance", "8km", "--reserve", "20%",
          "--iterations", "200", "-q", "-o", dir};
}

const std::string& haiti_run_dir() {
  static const std::string dir = [] {
    const HaitiFixture& f = haiti();
    return make_fixture_once("haiti-run", {f.image, f.model, f.launch}, [](const std::string& work) {
      const RunResult r = run_heatcover(haiti_run_args(work + "/run"));
      if (r.exit_code != 0) die("run exit " + std::to_string(r.exit_code) + ": " + r.err);
    }) + "/run";
  }();
  return dir;
}

}  // namespace heatcover::test
