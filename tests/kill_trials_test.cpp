// Kill trials: `s2d design` and the studio killed (SIGKILL) at random steps, and
// killed in the middle of their final writes. After every kill:
//   - the autosave loads, and holds the steps the run had reported as done, less one at most
//     (a step's autosave may be the write the kill cut short);
//   - what it holds is the start of what the uncut run does (no step lost or made up);
//   - the next run into the same folder keeps it under a name of its own and offers it;
//   - a file being replaced when the kill came is the previous one, whole.
// The trials' count: S2D_KILL_TRIALS (design, default 50), S2D_STUDIO_KILL_TRIALS (default 10);
// the sanitizer runs take fewer. S2D_BINARY and S2D_TEST_DATABASE come from CTest.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>

#include <gtest/gtest.h>

#include "engine/database/store.h"
#include "engine/io/atomic_file.h"
#include "engine/io/json_file.h"
#include "engine/retrieval/retrieval.h"
#include "engine/session/script.h"
#include "engine/session/session.h"

extern char** environ;

namespace s2d {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string env_or(const char* name, const std::string& fallback) {
    const char* v = std::getenv(name);
    return v && *v ? v : fallback;
}
int trials(const char* name, int fallback) { return std::atoi(env_or(name, std::to_string(fallback)).c_str()); }

const fs::path& binary() {
    static const fs::path p = env_or("S2D_BINARY", "");
    return p;
}
const fs::path& database_file() {
    static const fs::path p = env_or("S2D_TEST_DATABASE", "");
    return p;
}
fs::path fixture(const std::string& name) { return fs::path(S2D_FIXTURES_DIR) / name; }

fs::path scratch() {
    static const fs::path d = [] {
        fs::path p = fs::temp_directory_path() / ("s2d-kill-trials-" + std::to_string(::getpid()));
        fs::remove_all(p);
        fs::create_directories(p);
        return p;
    }();
    return d;
}

// A child process whose stdout is read line by line; stderr goes to a file beside its output.
class Child {
public:
    Child(const std::vector<std::string>& args, const fs::path& stderr_file,
          const std::vector<std::string>& extra_env = {}) {
        int pipe_fds[2];
        if (::pipe2(pipe_fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 1);
        posix_spawn_file_actions_addopen(&actions, 2, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        std::vector<char*> argv;
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        std::vector<std::string> env_strings;
        for (char** e = environ; *e; ++e) env_strings.push_back(*e);
        for (const std::string& e : extra_env) env_strings.push_back(e);
        std::vector<char*> envp;
        for (std::string& e : env_strings) envp.push_back(e.data());
        envp.push_back(nullptr);
        const int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), envp.data());
        posix_spawn_file_actions_destroy(&actions);
        ::close(pipe_fds[1]);
        out_ = pipe_fds[0];
        if (rc != 0) throw std::runtime_error("cannot start " + args[0]);
    }
    ~Child() {
        if (pid_ > 0) kill_now(), wait();
        if (out_ >= 0) ::close(out_);
    }

    // The next line of stdout, or nullopt at its end or past the deadline (then `timed_out`).
    std::optional<std::string> line(Clock::time_point deadline) {
        for (;;) {
            if (size_t nl = buffer_.find('\n'); nl != std::string::npos) {
                std::string l = buffer_.substr(0, nl);
                buffer_.erase(0, nl + 1);
                return l;
            }
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
            if (left <= 0) {
                timed_out = true;
                return std::nullopt;
            }
            pollfd p{out_, POLLIN, 0};
            if (::poll(&p, 1, int(left)) <= 0) continue;
            char chunk[4096];
            const ssize_t n = ::read(out_, chunk, sizeof chunk);
            if (n <= 0) return std::nullopt;
            buffer_.append(chunk, size_t(n));
        }
    }
    void kill_now() { ::kill(pid_, SIGKILL); }
    // The wait status.
    int wait() {
        int status = 0;
        ::waitpid(pid_, &status, 0);
        pid_ = -1;
        return status;
    }
    bool timed_out = false;

private:
    pid_t pid_ = -1;
    int out_ = -1;
    std::string buffer_;
};

// "... session at step C of S": (C, S).
std::optional<std::pair<size_t, size_t>> session_position(const std::string& line) {
    const size_t at = line.find("session at step ");
    size_t c = 0, n = 0;
    if (at == std::string::npos || std::sscanf(line.c_str() + at, "session at step %zu of %zu", &c, &n) != 2)
        return std::nullopt;
    return std::make_pair(c, n);
}

std::vector<nlohmann::json> steps_of(const fs::path& session_file) {
    const nlohmann::json j = io::read_json_file(session_file);
    return j.at("steps").get<std::vector<nlohmann::json>>();
}

class KillTrials : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        ASSERT_FALSE(binary().empty()) << "S2D_BINARY is not set";
        ASSERT_TRUE(fs::exists(database_file())) << "S2D_TEST_DATABASE " << database_file() << " is missing";
        db_ = new database::Database(database::read_database(database_file()));
        index_ = new retrieval::RetrievalIndex(*db_);
    }
    static void TearDownTestSuite() {
        delete index_;
        delete db_;
    }
    static database::Database* db_;
    static retrieval::RetrievalIndex* index_;

    // The session's recorded steps after each of the first k script steps (k = 0 .. all),
    // from the script run here, in this process, as `s2d design` runs it.
    static std::vector<std::vector<nlohmann::json>> histories(const fs::path& script) {
        const nlohmann::json steps = session::read_script(script);
        std::vector<std::vector<nlohmann::json>> out;
        for (size_t k = 0; k <= steps.size(); ++k) {
            session::Session s(*index_);
            session::ScriptOptions options;
            options.out_dir = scratch() / "reference";
            fs::create_directories(options.out_dir);
            options.step_pictures = false;
            session::run_script(s, nlohmann::json(std::vector<nlohmann::json>(steps.begin(), steps.begin() + long(k))),
                                script.parent_path(), options);
            out.push_back(s.steps());
        }
        return out;
    }

    // Checks what a killed run left after it had reported `done` script steps: its autosave
    // loads, and is what the run had recorded at that step or later, or one step before it (the
    // step whose autosave the kill cut short): its steps are the start of the history after some
    // script step j >= done - 1 and hold at least the steps of the history after done - 1.
    void check_autosave(const fs::path& autosave, size_t done, const std::vector<std::vector<nlohmann::json>>& history,
                        int trial) {
        if (done == 0 && !fs::exists(autosave)) return;
        ASSERT_TRUE(fs::exists(autosave)) << "trial " << trial << ": no autosave after " << done << " script steps";
        std::vector<nlohmann::json> kept;
        ASSERT_NO_THROW(kept = steps_of(autosave)) << "trial " << trial << ": the autosave is not a whole session file";
        const size_t from = done == 0 ? 0 : done - 1;
        EXPECT_GE(kept.size(), history[from].size())
            << "trial " << trial << ": the autosave is more than one step behind";
        bool matches = false;
        for (size_t j = from; j < history.size() && !matches; ++j)
            matches = kept.size() <= history[j].size() && std::equal(kept.begin(), kept.end(), history[j].begin());
        EXPECT_TRUE(matches) << "trial " << trial << ": the autosave's " << kept.size()
                             << " steps are not what the run had done after " << done << " script steps or later";
        EXPECT_NO_THROW(session::Session::load(autosave, *index_))
            << "trial " << trial << ": the autosave does not load";
    }
};
database::Database* KillTrials::db_ = nullptr;
retrieval::RetrievalIndex* KillTrials::index_ = nullptr;

std::vector<std::string> design_command(const fs::path& out) {
    return {
        binary().string(), "design",     database_file().string(), "--script", fixture("design_script.json").string(),
        "--out",           out.string(), "--no-pictures"};
}

TEST_F(KillTrials, DesignKilledAtRandomSteps) {
    // The uncut run: what every killed one must be the start of.
    const fs::path whole = scratch() / "design-whole";
    {
        Child c(design_command(whole), scratch() / "design-whole.err");
        while (c.line(Clock::now() + std::chrono::seconds(300))) {}
        ASSERT_FALSE(c.timed_out);
        const int status = c.wait();
        ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the uncut design run failed";
    }
    const std::vector<std::vector<nlohmann::json>> history = histories(fixture("design_script.json"));
    ASSERT_EQ(history.back(), steps_of(whole / "session.json")) << "the script run here differs from s2d design's";
    std::mt19937 rng(16);
    const int n = trials("S2D_KILL_TRIALS", 50);
    int reopened = 0;
    for (int trial = 0; trial < n; ++trial) {
        const fs::path out = scratch() / ("design-" + std::to_string(trial));
        // Kill after the K-th step line: K from 0 (before the first) to the script's last step;
        // the first trial is killed after its first step, so at least one run leaves work unsaved.
        const size_t drawn = std::uniform_int_distribution<size_t>(0, 14)(rng);
        const size_t kill_after = trial == 0 ? 1 : drawn;
        size_t lines = 0;
        {
            Child c(design_command(out), out.string() + ".err");
            const auto deadline = Clock::now() + std::chrono::seconds(300);
            if (kill_after == 0) c.kill_now();
            while (auto l = c.line(deadline)) {
                if (session_position(*l)) ++lines;
                if (lines == kill_after) c.kill_now();
            }
            ASSERT_FALSE(c.timed_out) << "trial " << trial << ": the run hung";
            c.wait();
        }
        check_autosave(out / "session.json.autosave", lines, history, trial);
        if (!fs::exists(out / "session.json.autosave")) continue;
        // Reopening the folder keeps the unsaved session and says where.
        const std::string before = io::read_file(out / "session.json.autosave");
        const bool finished = fs::exists(out / "session.json") && io::read_file(out / "session.json") == before;
        Child again(design_command(out), out.string() + ".again.err");
        std::string said;
        while (auto l = again.line(Clock::now() + std::chrono::seconds(300))) said += *l + "\n";
        ASSERT_FALSE(again.timed_out);
        const int status = again.wait();
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
            << "trial " << trial << ": the run after the kill failed";
        if (finished) continue;  // killed after its end: nothing was unsaved
        const fs::path kept = out / "session.recovered.json";
        EXPECT_NE(said.find("ended unsaved; its"), std::string::npos)
            << "trial " << trial << ": the unsaved session was not offered:\n"
            << said;
        ASSERT_TRUE(fs::exists(kept)) << "trial " << trial;
        EXPECT_EQ(io::read_file(kept), before)
            << "trial " << trial << ": the kept session is not the autosave the kill left";
        ++reopened;
    }
    RecordProperty("reopened", reopened);
    std::printf("kill trials: %d runs of s2d design killed, %d of them reopened with their unsaved session kept\n", n,
                reopened);
    EXPECT_GT(reopened, 0) << "no trial left an unsaved session to reopen: the trials tested nothing";
}

// The studio under Xvfb, playing the studio test's input; killed after a random number of
// session changes; then opened again on the same folder, which offers the unsaved session;
// the restore button brings it back.
TEST_F(KillTrials, StudioKilledAtRandomSteps) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (CTest runs this under xvfb-run)";
    const int n = trials("S2D_STUDIO_KILL_TRIALS", 10);
    std::mt19937 rng(17);
    int restored = 0;
    for (int trial = 0; trial < n; ++trial) {
        const fs::path out = scratch() / ("studio-" + std::to_string(trial));
        fs::create_directories(out);
        const size_t kill_after = std::uniform_int_distribution<size_t>(1, 9)(rng);
        size_t reported = 0, changes = 0;
        {
            Child c({binary().string(), "studio", database_file().string(), "--input",
                     fixture("studio_input.json").string(), "--out", out.string()},
                    out / "studio.err");
            const auto deadline = Clock::now() + std::chrono::seconds(300);
            while (auto l = c.line(deadline)) {
                if (auto pos = session_position(*l); pos && l->rfind("studio: session at step", 0) == 0)
                    reported = pos->second, ++changes;
                if (changes == kill_after) c.kill_now();
            }
            ASSERT_FALSE(c.timed_out) << "trial " << trial << ": the studio hung";
            c.wait();
        }
        const fs::path autosave = out / "studio-session.json.autosave";
        ASSERT_TRUE(fs::exists(autosave)) << "trial " << trial;
        const std::vector<nlohmann::json> kept = steps_of(autosave);
        EXPECT_GE(kept.size() + 1, reported) << "trial " << trial << ": the autosave is more than one step behind";
        EXPECT_NO_THROW(session::Session::load(autosave, *index_)) << "trial " << trial;
        const std::string before = io::read_file(autosave);
        // Saved by its "save" button after its last change: nothing unsaved to offer.
        const bool saved =
            fs::exists(out / "studio-session.json") && io::read_file(out / "studio-session.json") == before;
        // Opened again: offered, restored with the button.
        Child again({binary().string(), "studio", database_file().string(), "--input",
                     fixture("studio_restore.json").string(), "--out", out.string()},
                    out / "studio-again.err");
        std::string said;
        while (auto l = again.line(Clock::now() + std::chrono::seconds(300))) said += *l + "\n";
        ASSERT_FALSE(again.timed_out) << "trial " << trial;
        const int status = again.wait();
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
            << "trial " << trial << ": the reopened studio failed:\n"
            << said;
        if (saved) {
            EXPECT_EQ(said.find("ended unsaved"), std::string::npos)
                << "trial " << trial << ": a saved session offered again";
            continue;
        }
        EXPECT_NE(said.find("the last session ended unsaved; its " + std::to_string(kept.size()) + " steps are kept"),
                  std::string::npos)
            << "trial " << trial << ":\n"
            << said;
        EXPECT_EQ(io::read_file(out / "studio-session.recovered.json"), before) << "trial " << trial;
        // Restored: the session's last position is the kept session's length.
        EXPECT_NE(said.find("of " + std::to_string(kept.size()) + " (autosave"), std::string::npos)
            << "trial " << trial << ": the restore did not bring back the " << kept.size() << " steps:\n"
            << said;
        ++restored;
    }
    std::printf("kill trials: %d studio runs killed, %d of them restored with the restore button\n", n, restored);
    EXPECT_GT(restored, 0) << "no killed studio left an unsaved session to restore: the trials tested nothing";
}

// A kill in the middle of the final write leaves the file that was there, whole.
TEST_F(KillTrials, KillDuringFinalWritesLeavesThePreviousFile) {
    // `s2d design`'s session file: the uncut run's, then a run killed while replacing it.
    const fs::path out = scratch() / "final-session";
    {
        Child c(design_command(out), scratch() / "final-session.err");
        while (c.line(Clock::now() + std::chrono::seconds(300))) {}
        ASSERT_EQ(c.wait(), 0);
    }
    const std::string session_before = io::read_file(out / "session.json");
    {
        Child c(design_command(out), scratch() / "final-session-2.err",
                {"S2D_INJECT_FAULT=kill-in-write:session.json"});
        while (c.line(Clock::now() + std::chrono::seconds(300))) {}
        const int status = c.wait();
        ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the injected kill did not happen";
    }
    EXPECT_EQ(io::read_file(out / "session.json"), session_before);
    EXPECT_NO_THROW(session::Session::load(out / "session.json", *index_));

    // `s2d build`'s database: a small generated collection built once, then built again with
    // a kill in the middle of writing the database.
    const fs::path db = scratch() / "final.s2db";
    const std::vector<std::string> build = {binary().string(),
                                            "build",
                                            (scratch() / "final-sources").string(),
                                            "--views",
                                            "2",
                                            "--size",
                                            "64",
                                            "--vocab",
                                            "8",
                                            "--out",
                                            db.string()};
    {
        Child g({binary().string(), "generate", "--count", "6", "--out", (scratch() / "final-sources").string()},
                scratch() / "generate.err");
        while (g.line(Clock::now() + std::chrono::seconds(300))) {}
        ASSERT_EQ(g.wait(), 0) << "s2d generate failed";
        Child c(build, scratch() / "build.err");
        while (c.line(Clock::now() + std::chrono::seconds(600))) {}
        ASSERT_EQ(c.wait(), 0) << "s2d build failed";
    }
    const std::string db_before = io::read_file(db);
    {
        std::vector<std::string> again = build;
        again.insert(again.end() - 2, {"--vocab-samples", "3000"});  // another database, so the write has new bytes
        Child c(again, scratch() / "build-2.err", {"S2D_INJECT_FAULT=kill-in-write:final.s2db"});
        while (c.line(Clock::now() + std::chrono::seconds(600))) {}
        const int status = c.wait();
        ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the injected kill did not happen";
    }
    EXPECT_EQ(io::read_file(db), db_before);
    EXPECT_NO_THROW(database::read_database(db));
}

}  // namespace
}  // namespace s2d
