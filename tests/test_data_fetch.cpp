// `zsweep data fetch|list|verify` and the manifest behind them. There is no internet here, so
// the real binary fetches over loopback: tests/fetch_test_server.py serves a copy of the shared
// data directory on 127.0.0.1 (a port the kernel picks) and `--base-url` points fetch at it.
// The manifest itself is checked against the shared files, so it is right for the real ones.
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "datasets/data_dir.hpp"
#include "datasets/fetch/manifest.hpp"
#include "datasets/fetch/sha256.hpp"
#include "test_support.hpp"

extern char** environ;

#ifndef ZS_CLI_BINARY
#error "tests/CMakeLists.txt passes the zsweep binary's path as ZS_CLI_BINARY"
#endif

namespace {

namespace fs = std::filesystem;
using Env = std::map<std::string, std::optional<std::string>>;  // nullopt: unset in the child

constexpr const char* kPython = "/usr/bin/python3";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool is_proxy_variable(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower.size() >= 6 && lower.compare(lower.size() - 6, 6, "_proxy") == 0;
}

// The environment for a child: ours without proxies (loopback must be reached directly), then
// `changes` applied.
std::vector<std::string> child_environment(const Env& changes) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string kv = *e;
    const std::string name = kv.substr(0, kv.find('='));
    if (!is_proxy_variable(name) && !changes.count(name)) env.push_back(kv);
  }
  for (const auto& [name, value] : changes)
    if (value) env.push_back(name + "=" + *value);
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> p;
  for (std::string& s : strings) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

struct RunResult {
  int code = -1;  // exit status, or -1 when killed by a signal
  std::string out, err;
};

// Starts the zsweep binary with `args`; stdout and stderr go to files in `logs`. The child dies
// of SIGALRM after 60 s, so a hung transfer fails the test instead of stalling it.
pid_t start_zsweep(const std::vector<std::string>& args, const fs::path& logs, const Env& env = {},
                   rlim_t file_size_limit = RLIM_INFINITY) {
  // Prepared before fork: between fork and exec only async-signal-safe calls.
  std::vector<std::string> argv_s{ZS_CLI_BINARY};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<std::string> env_s = child_environment(env);
  std::vector<char*> argv = pointers(argv_s), envp = pointers(env_s);
  const std::string out_path = (logs / "stdout.txt").string(), err_path = (logs / "stderr.txt").string();
  const rlimit fsize{file_size_limit, file_size_limit};
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const int o = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0) ::_exit(126);
    ::dup2(o, 1);
    ::dup2(e, 2);
    if (file_size_limit != RLIM_INFINITY) {
      ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG, as on a full disk
      ::setrlimit(RLIMIT_FSIZE, &fsize);
    }
    ::alarm(60);
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  return pid;
}

RunResult wait_zsweep(pid_t pid, const fs::path& logs) {
  const std::string out_path = (logs / "stdout.txt").string(), err_path = (logs / "stderr.txt").string();
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  RunResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  return r;
}

RunResult run_zsweep(const std::vector<std::string>& args, const fs::path& logs, const Env& env = {},
                     rlim_t file_size_limit = RLIM_INFINITY) {
  return wait_zsweep(start_zsweep(args, logs, env, file_size_limit), logs);
}

// tests/fetch_test_server.py on 127.0.0.1, for the lifetime of this object. The server picks
// its own free port and reports it; it exits on SIGTERM (sent here) and by itself when this
// process is gone, so no test leaves it behind.
class LoopbackServer {
 public:
  // `mode` is "" (serve as is), "--truncate" or "--slow", applied to the file `path`.
  LoopbackServer(const fs::path& root, const fs::path& work, const std::string& mode = "",
                 const std::string& path = "") {
    REQUIRE(fs::exists(kPython));
    port_file_ = work / "port";
    log_ = work / "requests.log";
    fs::remove(port_file_);
    std::vector<std::string> argv_s{kPython, std::string(ZS_SOURCE_DIR) + "/tests/fetch_test_server.py",
                                    "--root", root.string(), "--port-file", port_file_.string(),
                                    "--log", log_.string()};
    if (!mode.empty()) argv_s.insert(argv_s.end(), {mode, path});
    std::vector<char*> argv = pointers(argv_s);
    const std::string err_path = (work / "server-stderr.txt").string();
    pid_ = ::fork();
    REQUIRE(pid_ >= 0);
    if (pid_ == 0) {
      const int e = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (e >= 0) ::dup2(e, 2);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!fs::exists(port_file_)) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        FAIL("the test HTTP server exited before listening: " << slurp(err_path));
      }
      if (std::chrono::steady_clock::now() > deadline) FAIL("the test HTTP server did not start in 20 s");
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    port_ = std::stoi(slurp(port_file_));
  }
  ~LoopbackServer() { stop(); }
  // Ends the server and waits for it. Call it before removing `work`: a request handler still
  // running (the slow mode's, after its client was interrupted) writes its log line there.
  void stop() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  LoopbackServer(const LoopbackServer&) = delete;
  LoopbackServer& operator=(const LoopbackServer&) = delete;

  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_); }
  // The requests served so far, one line each.
  std::string requests() const { return fs::exists(log_) ? slurp(log_) : std::string(); }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  fs::path port_file_, log_;
};

// A TCP port on 127.0.0.1 that is bound but not listening, for as long as this object lives:
// connecting to it is refused, and nothing else can take it meanwhile.
class RefusingPort {
 public:
  RefusingPort() {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    REQUIRE(fd_ >= 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    REQUIRE(::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    socklen_t len = sizeof a;
    REQUIRE(::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) == 0);
    port_ = ntohs(a.sin_port);
  }
  ~RefusingPort() { ::close(fd_); }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_); }

 private:
  int fd_ = -1;
  int port_ = 0;
};

std::vector<std::string> downloadable_paths() {
  std::vector<std::string> p;
  for (const zs::ManifestEntry& e : zs::data_manifest())
    if (e.downloadable()) p.push_back(e.path);
  return p;
}

// The downloadable files before `path` in manifest order: what a fetch failing on `path` keeps.
std::set<std::string> downloadable_before(const std::string& path) {
  std::set<std::string> s;
  for (const std::string& p : downloadable_paths()) {
    if (p == path) break;
    s.insert(p);
  }
  return s;
}

// Every file under `dir` (hidden ones included), relative and sorted; empty when `dir` is absent.
std::set<std::string> files_under(const fs::path& dir) {
  std::set<std::string> s;
  if (!fs::exists(dir)) return s;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (!e.is_directory()) s.insert(fs::relative(e.path(), dir).generic_string());
  return s;
}

// work/served: a copy of the shared data directory's downloadable files, laid out as in the
// manifest. False when the shared data is missing (reported by shared_data), `work` removed.
bool copy_shared_data(const fs::path& work) {
  const fs::path to = work / "served";
  for (const std::string& p : downloadable_paths()) {
    const std::string from = zs::test::shared_data(p);
    if (from.empty()) {
      fs::remove_all(work);
      return false;
    }
    fs::create_directories((to / p).parent_path());
    fs::copy_file(from, to / p, fs::copy_options::overwrite_existing);
  }
  return true;
}

void flip_one_byte(const fs::path& p, std::uintmax_t at) {
  std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(static_cast<std::streamoff>(at));
  const char c = static_cast<char>(f.get());
  f.seekp(static_cast<std::streamoff>(at));
  f.put(static_cast<char>(c ^ 0x5a));
}

const zs::ManifestEntry& manifest_entry(const std::string& path) {
  for (const zs::ManifestEntry& e : zs::data_manifest())
    if (e.path == path) return e;
  FAIL("no manifest entry " << path);
  static const zs::ManifestEntry none;
  return none;
}

}  // namespace

TEST_CASE("SHA-256 gives the FIPS 180-2 digests", "[fetch]") {
  CHECK(zs::sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(zs::sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(zs::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  const std::string million(1000000, 'a');  // many update() calls' worth
  zs::Sha256 h;
  for (std::size_t at = 0; at < million.size(); at += 4096) h.update(million.data() + at, std::min<std::size_t>(4096, million.size() - at));
  CHECK(h.hex_digest() == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("the manifest parser refuses unsafe paths, bad checksums and files without a source", "[fetch]") {
  auto manifest_with = [](const std::string& fields) {
    return R"({"files": [{"dataset": "d", "origin": "o", "licence": "l", )" + fields + "}]}";
  };
  const std::string sha = "\"sha256\": \"" + std::string(64, 'a') + "\"";
  const std::string good = manifest_with("\"path\": \"a/b.bin\", \"bytes\": 3, " + sha + ", \"url\": \"https://x/y\"");
  REQUIRE(zs::parse_manifest(good, "m").size() == 1);
  CHECK(zs::parse_manifest(good, "m")[0].downloadable());
  for (const std::string& bad : {
           manifest_with("\"path\": \"../b.bin\", \"bytes\": 3, " + sha + ", \"url\": \"https://x/y\""),
           manifest_with("\"path\": \"/etc/b\", \"bytes\": 3, " + sha + ", \"url\": \"https://x/y\""),
           manifest_with("\"path\": \"a//b\", \"bytes\": 3, " + sha + ", \"url\": \"https://x/y\""),
           manifest_with("\"path\": \"a b\", \"bytes\": 3, " + sha + ", \"url\": \"https://x/y\""),
           manifest_with("\"path\": \"a\", \"bytes\": 0, " + sha + ", \"url\": \"https://x/y\""),
           manifest_with("\"path\": \"a\", \"bytes\": 3, \"sha256\": \"ABC\", \"url\": \"https://x/y\""),
           manifest_with("\"path\": \"a\", \"bytes\": 3, " + sha),                                           // no source
           manifest_with("\"path\": \"a\", \"bytes\": 3, " + sha + ", \"url\": \"https://x\", \"derived\": \"d\""),  // both
           manifest_with("\"path\": \"a\", \"bytes\": 3, " + sha + ", \"url\": \"ftp://x/y\""),
           std::string("{\"files\": []}"),
           std::string("not json"),
       }) {
    INFO(bad);
    CHECK_THROWS_AS(zs::parse_manifest(bad, "m"), std::runtime_error);
  }
}

TEST_CASE("the manifest lists every file zsweep reads, with the sizes and checksums of the shared files", "[fetch]") {
  const std::vector<zs::ManifestEntry>& m = zs::data_manifest();
  std::set<std::string> listed;
  for (const zs::ManifestEntry& e : m) listed.insert(e.path);
  // What the registry (spx*, bluntfin, post) and the tests read from the data directory.
  for (const char* needed : {"spx.off", "plot3d/bluntfinxyz.bin", "plot3d/bluntfinq.bin", "plot3d/postxyz.bin",
                             "plot3d/postq.bin", "authors/SPX.TF", "authors/cleanSPX.tf", "authors/EXPANDED.TF",
                             "derived/bluntfin_tet5_rho.off.gz", "derived/post_tet5_vmag.off.gz"})
    CHECK(listed.count(needed) == 1);
  for (const zs::ManifestEntry& e : m) {
    INFO(e.path);
    if (e.downloadable()) {
      // Pinned: the URL names a full 40-digit commit, never a branch.
      CHECK(e.url.rfind("https://", 0) == 0);
      bool pinned = false;
      for (std::size_t at = e.url.find('/'); at != std::string::npos && !pinned; at = e.url.find('/', at + 1)) {
        const std::string part = e.url.substr(at + 1, e.url.find('/', at + 1) - at - 1);
        pinned = part.size() == 40 && part.find_first_not_of("0123456789abcdef") == std::string::npos;
      }
      CHECK(pinned);
    } else {
      CHECK(e.derived.find("built from") != std::string::npos);
    }
    const std::string path = zs::test::shared_data(e.path);
    if (path.empty()) continue;
    CHECK(fs::file_size(path) == e.bytes);
    CHECK(zs::sha256_hex_of_file(path) == e.sha256);
  }
}

TEST_CASE("the data directory is $ZS_DATA_DIR, else ../shared/datasets, else the download folder", "[fetch]") {
  struct Saved {
    std::string name;
    std::optional<std::string> value;
  };
  std::vector<Saved> saved;
  for (const char* n : {"ZS_DATA_DIR", "XDG_DATA_HOME", "HOME"}) {
    const char* v = std::getenv(n);
    saved.push_back({n, v ? std::optional<std::string>(v) : std::nullopt});
  }
  struct Restore {
    std::vector<Saved>& s;
    ~Restore() {
      for (const Saved& v : s) v.value ? ::setenv(v.name.c_str(), v.value->c_str(), 1) : ::unsetenv(v.name.c_str());
    }
  } restore{saved};

  ::unsetenv("ZS_DATA_DIR");
  ::setenv("XDG_DATA_HOME", "/xdg/data", 1);
  ::setenv("HOME", "/home/someone", 1);
  std::vector<std::string> c = zs::data_dir_candidates();
  REQUIRE(c.size() >= 2);
  CHECK(c.front() == "../shared/datasets");
  CHECK(c.back() == "/xdg/data/zsweep");
  CHECK(zs::default_download_dir() == std::optional<std::string>("/xdg/data/zsweep"));
  CHECK(zs::data_dir_search_path().find("zsweep data fetch") != std::string::npos);

  ::setenv("XDG_DATA_HOME", "relative/ignored", 1);  // the XDG spec: a relative path is invalid
  CHECK(zs::default_download_dir() == std::optional<std::string>("/home/someone/.local/share/zsweep"));
  ::unsetenv("XDG_DATA_HOME");
  CHECK(zs::data_dir_candidates().back() == "/home/someone/.local/share/zsweep");
  ::unsetenv("HOME");
  CHECK(!zs::default_download_dir());

  ::setenv("ZS_DATA_DIR", "/explicit", 1);  // when set, the only place looked
  CHECK(zs::data_dir_candidates() == std::vector<std::string>{"/explicit"});
}

TEST_CASE("data fetch downloads and verifies every file over loopback, and a second run downloads nothing",
          "[fetch][cli]") {
  const fs::path work = zs::test::scratch_dir("fetch-all");
  if (!copy_shared_data(work)) return;
  const fs::path dir = work / "data";
  std::set<std::string> expected;
  for (const std::string& p : downloadable_paths()) expected.insert(p);
  {
    LoopbackServer server(work / "served", work);
    const RunResult r = run_zsweep({"data", "fetch", "--dir", dir.string(), "--base-url", server.url()}, work);
    INFO("stdout: " << r.out << "\nstderr: " << r.err);
    REQUIRE(r.code == 0);
    CHECK(files_under(dir) == expected);  // no temporaries, no derived files
    for (const std::string& p : expected) {
      const zs::ManifestEntry& e = manifest_entry(p);
      CHECK(zs::sha256_hex_of_file((dir / p).string()) == e.sha256);
      CHECK(r.err.find(p + ": " + std::to_string(e.bytes) + " bytes, sha256 verified") != std::string::npos);
    }
    CHECK(r.err.find("not downloadable") != std::string::npos);  // the derived files are named as such
    CHECK(r.out.find("export ZS_DATA_DIR=" + dir.string()) != std::string::npos);

    const std::string served_before = server.requests();
    CHECK(std::count(served_before.begin(), served_before.end(), '\n') == static_cast<long>(expected.size()));
    const RunResult again = run_zsweep({"data", "fetch", "--dir", dir.string(), "--base-url", server.url()}, work);
    INFO("second run stderr: " << again.err);
    CHECK(again.code == 0);
    CHECK(server.requests() == served_before);  // nothing asked of the server
    CHECK(again.out.find("0 files downloaded") != std::string::npos);
    CHECK(again.err.find("already present and verified") != std::string::npos);
  }
  // With the server gone, a third run still succeeds: everything is there, nothing to fetch.
  CHECK(run_zsweep({"data", "fetch", "--dir", dir.string(), "--base-url", RefusingPort().url()}, work).code == 0);

  const RunResult verify = run_zsweep({"data", "verify", "--dir", dir.string()}, work);
  INFO("verify: " << verify.out << verify.err);
  CHECK(verify.code == 0);
  CHECK(verify.out.find(std::to_string(expected.size()) + " verified, 2 missing, 0 not as the manifest says") !=
        std::string::npos);

  // A file changed afterwards: verify fails naming it, list shows it, fetch replaces it.
  flip_one_byte(dir / "authors/SPX.TF", 100);
  const RunResult bad = run_zsweep({"data", "verify", "--dir", dir.string()}, work);
  CHECK(bad.code == 1);
  CHECK(bad.err.find("authors/SPX.TF: WRONG CHECKSUM: sha256 ") != std::string::npos);
  const RunResult list = run_zsweep({"data", "list", "--dir", dir.string()}, work);
  CHECK(list.code == 0);
  CHECK(list.out.find("WRONG CHECKSUM") != std::string::npos);
  CHECK(list.out.find("licence: BSD-3-Clause") != std::string::npos);
  CHECK(list.out.find("derived: built from plot3d/postxyz.bin") != std::string::npos);
  {
    LoopbackServer server(work / "served", work);
    const RunResult refetch = run_zsweep({"data", "fetch", "--dir", dir.string(), "--base-url", server.url()}, work);
    INFO("refetch stderr: " << refetch.err);
    CHECK(refetch.code == 0);
    CHECK(refetch.out.find("1 file downloaded") != std::string::npos);
  }
  CHECK(zs::sha256_hex_of_file((dir / "authors/SPX.TF").string()) == manifest_entry("authors/SPX.TF").sha256);
  CHECK(files_under(dir) == expected);
  fs::remove_all(work);
}

TEST_CASE("data fetch refuses a corrupted file, naming the checksums, and keeps nothing of it", "[fetch][cli]") {
  const fs::path work = zs::test::scratch_dir("fetch-corrupt");
  if (!copy_shared_data(work)) return;
  const std::string victim = "plot3d/postq.bin";
  flip_one_byte(work / "served" / victim, 1000);  // same size: only the checksum can tell
  const std::string wrong_sha = zs::sha256_hex_of_file((work / "served" / victim).string());
  const fs::path dir = work / "data";
  LoopbackServer server(work / "served", work);
  const RunResult r = run_zsweep({"data", "fetch", "--dir", dir.string(), "--base-url", server.url()}, work);
  INFO("stderr: " << r.err);
  CHECK(r.code == 1);
  CHECK(r.err.find("error: " + victim + " from " + server.url() + "/" + victim + ": checksum mismatch: sha256 " +
                   wrong_sha + ", the manifest says " + manifest_entry(victim).sha256) != std::string::npos);
  CHECK(r.out.empty());
  CHECK(files_under(dir) == downloadable_before(victim));  // the verified ones kept; no temporary, no victim
  server.stop();
  fs::remove_all(work);
}

TEST_CASE("data fetch leaves no partial file when the server stops mid-file", "[fetch][cli]") {
  const fs::path work = zs::test::scratch_dir("fetch-cut");
  if (!copy_shared_data(work)) return;
  const std::string victim = "plot3d/postxyz.bin";
  const fs::path dir = work / "data";
  LoopbackServer server(work / "served", work, "--truncate", victim);
  const RunResult r = run_zsweep({"data", "fetch", "--dir", dir.string(), "--base-url", server.url()}, work);
  INFO("stderr: " << r.err);
  CHECK(r.code == 1);
  CHECK(r.err.find("error: " + victim + ": " + server.url() + "/" + victim + ": the connection closed after ") !=
        std::string::npos);
  CHECK(r.err.find("nothing was kept") != std::string::npos);
  CHECK(files_under(dir) == downloadable_before(victim));
  server.stop();
  fs::remove_all(work);
}

TEST_CASE("data fetch fails clearly on an HTTP error and on a refused connection, leaving nothing", "[fetch][cli]") {
  const fs::path work = zs::test::scratch_dir("fetch-http");
  if (!copy_shared_data(work)) return;
  const fs::path dir = work / "data";
  {
    const std::string missing = downloadable_paths().front();
    fs::remove(work / "served" / missing);
    LoopbackServer server(work / "served", work);
    const RunResult r = run_zsweep({"data", "fetch", "--dir", dir.string(), "--base-url", server.url()}, work);
    INFO("stderr: " << r.err);
    CHECK(r.code == 1);
    CHECK(r.err.find(server.url() + "/" + missing + ": the server answered HTTP 404") != std::string::npos);
    CHECK(!fs::exists(dir));  // the folder fetch made is removed again when it stays empty
  }
  {
    RefusingPort refusing;
    const RunResult r = run_zsweep({"data", "fetch", "--dir", dir.string(), "--base-url", refusing.url()}, work);
    INFO("stderr: " << r.err);
    CHECK(r.code == 1);
    CHECK(r.err.find("cannot connect to 127.0.0.1") != std::string::npos);
    CHECK(r.err.find("no network") != std::string::npos);
    CHECK(!fs::exists(dir));
  }
  CHECK(run_zsweep({"data", "fetch", "--dir", dir.string(), "--base-url", "ftp://x"}, work).code == 2);
  CHECK(run_zsweep({"data", "nonsense"}, work).code == 2);
  CHECK(run_zsweep({"data", "fetch", "--help"}, work).code == 0);
  fs::remove_all(work);
}

TEST_CASE("data fetch leaves no partial file when a write fails, as on a full disk", "[fetch][cli]") {
  const fs::path work = zs::test::scratch_dir("fetch-full");
  if (!copy_shared_data(work)) return;
  const fs::path dir = work / "data";
  LoopbackServer server(work / "served", work);
  // RLIMIT_FSIZE makes write() fail part-way (EFBIG), the same path as ENOSPC on a full disk.
  const std::string first = downloadable_paths().front();
  REQUIRE(manifest_entry(first).bytes > 100000);
  const RunResult r =
      run_zsweep({"data", "fetch", "--dir", dir.string(), "--base-url", server.url()}, work, {}, 64 * 1024);
  INFO("stderr: " << r.err);
  CHECK(r.code == 1);
  CHECK(r.err.find("cannot write " + (dir / first).string() + ": File too large") != std::string::npos);
  CHECK(!fs::exists(dir));
  server.stop();
  fs::remove_all(work);
}

TEST_CASE("data fetch without --dir puts the data in $XDG_DATA_HOME/zsweep", "[fetch][cli]") {
  const fs::path work = zs::test::scratch_dir("fetch-xdg");
  if (!copy_shared_data(work)) return;
  LoopbackServer server(work / "served", work);
  const RunResult r = run_zsweep({"data", "fetch", "--base-url", server.url()}, work,
                                 {{"XDG_DATA_HOME", (work / "xdg").string()}, {"ZS_DATA_DIR", std::nullopt}});
  INFO("stderr: " << r.err);
  CHECK(r.code == 0);
  CHECK(files_under(work / "xdg" / "zsweep").size() == downloadable_paths().size());
  CHECK(r.out.find("export ZS_DATA_DIR=" + (work / "xdg" / "zsweep").string()) != std::string::npos);
  server.stop();
  fs::remove_all(work);
}

// SIGTERM rather than Ctrl-C's SIGINT, which the same handler takes: a test run from a
// non-interactive shell's background job may inherit SIGINT ignored, and then it stays ignored.
TEST_CASE("data fetch interrupted mid-file (SIGTERM) leaves no partial file", "[fetch][cli]") {
  const fs::path work = zs::test::scratch_dir("fetch-sigint");
  if (!copy_shared_data(work)) return;
  const std::string victim = downloadable_paths().front();
  const fs::path dir = work / "data";
  LoopbackServer server(work / "served", work, "--slow", victim);
  const pid_t pid = start_zsweep({"data", "fetch", "--dir", dir.string(), "--base-url", server.url()}, work);
  // Interrupt once the download is under way: its temporary file exists.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (files_under(dir).empty() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const std::set<std::string> during = files_under(dir);
  const auto waited = std::chrono::steady_clock::now();
  ::kill(pid, SIGTERM);
  const RunResult r = wait_zsweep(pid, work);
  // What a failure needs to be told apart (seen once in a loaded parallel run, not reproduced):
  // the files the interruption found, how long the fetch took to stop, its exit code and stderr.
  std::string found;
  for (const std::string& f : during) found += " " + f;
  INFO("files when interrupted:" << found << "; stopped "
                                 << std::chrono::duration<double>(std::chrono::steady_clock::now() - waited).count()
                                 << " s after SIGTERM, exit code " << r.code << "; stderr: " << r.err);
  REQUIRE(during.size() == 1);
  CHECK(during.begin()->find(".part-") != std::string::npos);
  CHECK(r.code == 1);
  CHECK(r.err.find(server.url() + "/" + victim + ": interrupted; nothing was kept") != std::string::npos);
  CHECK(!fs::exists(dir));
  server.stop();
  fs::remove_all(work);
}
