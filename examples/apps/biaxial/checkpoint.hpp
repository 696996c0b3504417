/// @brief The biaxial run's checkpoint: its command line and id, the preparation's results, the shearing
/// so far and the World, in one file written atomically (docs/biaxial.md, checkpoints).
#pragma once

#include <sys/stat.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include "dem2d/archive.hpp"
#include "dem2d/checkpoint.hpp"
#include "fingerprint.hpp"
#include "interruption.hpp"
#include "options.hpp"
#include "paths.hpp"
#include "pictures.hpp"
#include "preparation.hpp"
#include "result_set.hpp"
#include "shearing.hpp"

namespace biaxial {

inline constexpr std::array<char, 8> checkpoint_magic{'B', 'I', 'A', 'X', 'I', 'A', 'L', 'C'};
inline constexpr std::uint32_t checkpoint_version = 4;

/// Who the checkpoint belongs to: read first, to rebuild the options before the World is made.
struct RunHeader {
  std::string run_id;
  std::string out;                ///< absolute --out
  std::vector<std::string> args;  ///< the command line after the program name
  std::uint64_t resumes = 0;      ///< how many times the run was continued so far
  std::string parameters;         ///< fingerprint() of the run's effective options
};

/// The sizes of the structs stored whole: a checkpoint of a build where one differs is refused.
struct RunLayout {
  std::uint64_t preparation = sizeof(Preparation), row = sizeof(Row), energy = sizeof(dem2d::Energy);
  std::uint64_t disk = sizeof(Snapshot::Disk), force = sizeof(Snapshot::Force), crack = sizeof(Snapshot::Crack);
};

/// What the outputs need of the run besides the World and the Shearing.
struct RunState {
  RunHeader header;
  Preparation prep;
  double initial_energy = 0;  ///< stored + kinetic energy when shearing began, J
};

// Members that are not trivially copyable, for dem2d's archive (one function writes and reads).
static_assert(std::is_trivially_copyable_v<Preparation> && std::is_trivially_copyable_v<Row> &&
                  std::is_trivially_copyable_v<dem2d::Energy>,
              "a checkpointed struct gained a member that is not trivially copyable: give it a fields()");
template <class A>
void fields(A& a, RunHeader& h) {
  a(h.run_id)(h.out)(h.args)(h.resumes)(h.parameters);
}
template <class A>
void fields(A& a, Snapshot& s) {
  a(s.strain)(s.left)(s.right)(s.bottom)(s.top)(s.disks)(s.forces)(s.cracks)(s.segments);
}
template <class A>
void fields(A& a, Shearing& s) {
  a(s.rows)(s.cracks_by_mode)(s.snapshots)(s.strain_rate)(s.platen_speed)(s.inertial_number_max)(s.steps);
  a(s.seconds)(s.cpu_seconds)(s.rnb_min)(s.rnb_max)(s.energy);
  a(s.started)(s.h0)(s.a0)(s.next_row);
}
template <class A>
void fields(A& a, RunState& r) {  // the header goes first, on its own (read_checkpoint_header)
  a(r.prep)(r.initial_energy);
}

/// Writes `path` (through path.tmp and a rename).
template <class World>
void save_checkpoint(const std::string& path, const RunState& run, const Shearing& shearing, const World& world) {
  dem2d::ArchiveWriter a;
  a(run.header)(RunLayout{})(run)(shearing);
  dem2d::save_world(a, world);
  a.write(path, checkpoint_magic, checkpoint_version);
}

/// The header alone (throws dem2d::checkpoint_error naming the file if it is not a readable checkpoint).
inline RunHeader read_checkpoint_header(const std::string& path) {
  dem2d::ArchiveReader a(path, checkpoint_magic, checkpoint_version);
  RunHeader h;
  a(h);
  return h;
}

/// Replaces `run`, `shearing` and `world` by the checkpoint's; `world` must be made with the run's laws.
template <class World>
void load_checkpoint(const std::string& path, RunState& run, Shearing& shearing, World& world) {
  dem2d::ArchiveReader a(path, checkpoint_magic, checkpoint_version);
  RunLayout recorded;
  const RunLayout here;
  a(run.header)(recorded);
  a.expect(recorded.preparation, here.preparation, "sizeof Preparation");
  a.expect(recorded.row, here.row, "sizeof Row");
  a.expect(recorded.energy, here.energy, "sizeof dem2d::Energy");
  a.expect(recorded.disk + recorded.force + recorded.crack, here.disk + here.force + here.crack,
           "sizeof a snapshot's disk, force and crack");
  a(run)(shearing);
  dem2d::load_world(a, world);
  a.finish();
  if (!shearing.started || shearing.rows.empty() || shearing.rows.size() != shearing.cracks_by_mode.size())
    a.fail("inconsistent state: the shearing rows");
}

/// A --resume that cannot continue (status 2, without the usage text: the options are not at fault).
struct resume_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The options of the run that `given.resume` continues: its own command line and --out, with
/// `given`'s --checkpoint-every if set; --resume resolved by the kernel. Refused before any work: a
/// folder with no checkpoint (or one that is not a regular file), a complete set (a checkpoint a stop
/// in the commit left), a folder on another file system than OUT (the set is moved by a rename), and a
/// command line that gives other parameters than the run had (the checkpoint's fingerprint).
inline Options resumed_options(const Options& given) {
  const std::string dir = resolve_path("--resume", given.resume, false);
  const std::string path = dir + "/" + checkpoint_name;
  struct stat folder {};
  if (::stat(dir.c_str(), &folder) != 0 || !S_ISDIR(folder.st_mode))
    throw resume_error("option --resume: " + given.resume + " is not a folder");
  if (::lstat(path.c_str(), &folder) != 0)
    throw resume_error("option --resume: " + given.resume + " holds no " + checkpoint_name +
                       " (give the folder an interrupted run named, OUT.partial-RUNID)");
  RunHeader h;
  try {
    h = read_checkpoint_header(path);
  } catch (const dem2d::checkpoint_error& e) {
    throw resume_error(std::string("option --resume: ") + e.what());
  }
  if (dir == h.out)
    throw resume_error("option --resume: " + given.resume + " is the run's complete result set (its " +
                       checkpoint_name + " was left by a stop while the set was moved into place): nothing to resume");
  const std::string out = resolve_path("--out (of the checkpoint)", h.out, true);
  struct stat here {
  }, there{};
  if (::stat(dir.c_str(), &here) == 0 && ::stat(detail::split_last(out).first.c_str(), &there) == 0 &&
      here.st_dev != there.st_dev)
    throw resume_error("option --resume: " + dir + " is on another file system than its --out " + out +
                       ", where the set is moved by a rename: move the folder back beside " + out +
                       " (or copy it there), then resume it");
  if (is_within(out, dir)) throw resume_error("option --resume: the run's --out " + out + " is inside " + dir);
  std::vector<const char*> argv{"biaxial"};
  for (const std::string& a : h.args) argv.push_back(a.c_str());
  Options o = parse_options(int(argv.size()), argv.data());
  const std::string difference = fingerprint_difference(h.parameters, fingerprint(o));
  if (!difference.empty())
    throw resume_error("option --resume: " + path +
                       " is of a run with other parameters than its command line gives in "
                       "this build: " +
                       difference + "; it cannot be continued (run it again from the start)");
  o.out = out;
  o.resume = dir;
  if (given.checkpoint_every > 0) o.checkpoint_every = given.checkpoint_every;
  return o;
}

/// What to say of the folders of earlier runs left beside `set.out()` (ResultSet::interrupted_runs),
/// none of which is removed: one with a checkpoint of this OUT can be resumed; any other is named, with
/// why it holds nothing to resume.
inline std::vector<std::string> interrupted_notes(const ResultSet& set) {
  std::vector<std::string> notes;
  for (const std::string& d : set.interrupted_runs()) {
    std::string why;
    struct stat st {};
    try {
      if (::lstat((d + "/" + checkpoint_name).c_str(), &st) != 0)
        why = std::string("it holds no ") + checkpoint_name;
      else if (read_checkpoint_header(d + "/" + checkpoint_name).out != set.out())
        why = "its checkpoint is of another --out";
    } catch (const dem2d::checkpoint_error& e) {
      why = e.what();
    }
    notes.push_back(why.empty()
                        ? "an interrupted run's folder is left beside: continue it with biaxial --resume " +
                              shell_quoted(d) + ", or remove it"
                        : d + " is left beside, with nothing to resume (" + why + "): remove it if you do not need it");
  }
  return notes;
}

/// shear()'s after-step hook: a checkpoint every `every` shearing steps (0: none) and one when a stopping
/// signal came (interruption.hpp), after which it throws `interrupted` with how to continue.
template <class World>
class Checkpoints {
 public:
  Checkpoints(const ResultSet& set, const RunState& run, const World& world, const Shearing& resumed,
              std::uint64_t every)
      : set_(set), run_(run), world_(world), every_(every), seconds_(resumed.seconds), cpu_(resumed.cpu_seconds) {}

  void operator()(Shearing& sh) const {
    const int signal = interruption::requested();
    if (signal == 0 && (every_ == 0 || sh.steps % every_ != 0)) return;
    save(sh);
    if (signal == 0) return;
    // The strain the platens have reached (shearing.hpp's), not that of the last table row.
    const auto& w = world_.walls();
    const double strain = 1 - double(w[top].point.y() - w[bottom].point.y()) / sh.h0;
    char at[128];
    std::snprintf(at, sizeof at, "at axial strain %.4g %% (shearing step %llu)", 100 * strain,
                  static_cast<unsigned long long>(sh.steps));
    throw interrupted(signal, std::string("interrupted by ") + interruption::name(signal) + " " + at +
                                  "; checkpoint written, " + set_.out() +
                                  " is as it was. Continue with: biaxial --resume " + shell_quoted(set_.dir()));
  }

  /// Writes the checkpoint of `sh` now (its timings brought up to date).
  void save(Shearing& sh) const {
    sh.seconds = seconds_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    sh.cpu_seconds = cpu_ + cpu_seconds() - cpu_start_;
    save_checkpoint(set_.file(checkpoint_name), run_, sh, world_);
  }

 private:
  const ResultSet& set_;
  const RunState& run_;
  const World& world_;
  std::uint64_t every_;
  double seconds_, cpu_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double cpu_start_ = cpu_seconds();
};

}  // namespace biaxial
