#include "cli/solve_common.hpp"

#include <fmt/core.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "io/html_export.hpp"
#include "post/plan_file.hpp"
#include "post/postprocess.hpp"
#include "post/report.hpp"
#include "post/time_parameterization.hpp"
#include "post/trajectory_csv.hpp"
#include "task/plan.hpp"

namespace asymov::cli {

void addSolveOptions(CLI::App& cmd, SolveOptions& o) {
  cmd.add_option("problem", o.problem, "links file (docs/links-format.md), or a folder holding one")->required();
  addPlannerOptions(cmd, o, PlannerCommand::kSolve);
  cmd.add_flag("--no-shortcut", o.noShortcut, "post-processing: keep the search's paths (no shortcuts)");
  cmd.add_flag("--no-coordination", o.noCoordination,
               "post-processing: the steps one after another (no overlap in time between robots)");
}

std::filesystem::path findLinksFile(const std::string& problem) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p(problem);
  if (fs::is_directory(p, ec)) {
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(p, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.size() > 11 && name.ends_with(".links.yaml")) found.push_back(entry.path());
    }
    if (found.size() == 1) return found[0];
    std::sort(found.begin(), found.end());
    std::string names;
    for (const auto& f : found) names += " " + f.filename().string();
    throw InputError(SourceLocation{problem, 0, 0}, found.empty()
                                                        ? "no *.links.yaml file in this folder"
                                                        : "several links files in this folder; name one:" + names);
  }
  if (!fs::is_regular_file(p, ec)) throw InputError(SourceLocation{problem, 0, 0}, "no such file or folder");
  return p;
}

namespace {

// "8 roadmaps: 720 nodes, 1093 edges, 5120 verdicts; 14 placements" (what a roadmaps file holds).
std::string keptSummary(const hybrid::KeptRoadmaps& k) {
  std::size_t nodes = 0, edges = 0, verdicts = 0;
  for (const auto& r : k.roadmaps) {
    nodes += r.nodes.size();
    edges += r.edges.size();
    for (const auto& v : r.verdicts)
      verdicts += v.verdicts.freeNodes.size() + v.verdicts.blockedNodes.size() + v.verdicts.freeEdges.size() +
                  v.verdicts.blockedEdges.size();
  }
  return fmt::format("{} roadmaps: {} nodes, {} edges, {} verdicts; {} placements", k.roadmaps.size(), nodes, edges,
                     verdicts, k.placements.size());
}

// --roadmaps: the model's roadmaps, grown by this run, written back.
void writeRoadmaps(const std::string& file, const hybrid::GeometricModel& model, bool quiet) {
  Timer timer;
  const hybrid::KeptRoadmaps kept = model.kept();
  hybrid::writeKeptRoadmaps(file, kept);
  if (!quiet) fmt::print("kept roadmaps: wrote {} ({}) in {:.3f} s\n", file, keptSummary(kept), timer.seconds());
}

// The status line, the plan and, unless quiet, the search's statistics; why when not solved.
void printSearchResult(const hybrid::PlannerResult& r, bool quiet) {
  const auto& s = r.stats;
  fmt::print("status: {} ({} steps, {:.3f} s search{})\n", hybrid::toString(r.status), s.steps, s.searchSeconds,
             r.stopReason.empty() ? "" : ", " + r.stopReason);
  if (r.solution) {
    fmt::print("plan ({} actions):\n", r.plan.size());
    for (const auto& line : r.plan) fmt::print("  {}\n", line);
  }
  if (!quiet) {
    fmt::print(
        "search: {} steps, {} states, {} learning actions ({} useful), {} actions applied, {} evaluations, "
        "{} pending re-tried after a merge, {} blocked motions, {} adaptations, {} re-instantiations\n",
        s.steps, s.states, s.learningActions, s.usefulLearning, s.actionsApplied, s.evaluations, s.pendingWoken,
        s.blockedMotions, s.adaptations, s.reinstantiations);
    fmt::print(
        "time: set-up {:.3f} s, static roadmaps {:.3f} s, search {:.3f} s (learning {:.3f} s), plan reduction "
        "and certification {:.3f} s; {} collision checks\n",
        s.setupSeconds, s.staticSeconds, s.searchSeconds, s.learningSeconds, s.reduceSeconds, s.collisionChecks);
    if (r.solution)
      fmt::print(
          "plan reduction: {} actions found, {} kept (steps dropped, and detours of one robot merged, "
          "where the plan stays valid); {}{}\n",
          s.planLengthFound, r.plan.size(),
          s.planCertified ? "every motion certified free of the static world"
                          : "a motion NOT certified free of the static world (the fine check judges it)",
          s.certificationReplays || s.rejectedGoals
              ? fmt::format(" ({} replays, {} goal states left for an edge that could not be, {} states "
                            "left whose histories cross such an edge)",
                            s.certificationReplays, s.rejectedGoals, s.leftStates)
              : "");
    fmt::print("roadmaps:\n");
    for (const auto& m : r.roadmaps)
      fmt::print("  {:45} {:5} nodes {:5} edges {:4} components\n", m.name, m.nodes, m.edges, m.components);
  }
  for (const auto& line : r.explanation) fmt::print("why: {}\n", line);
}

// Post-processing of a solution, with its summary line.
post::Trajectories postprocessSolution(const hybrid::HybridProblem& problem, const hybrid::Solution& solution,
                                       const SolveOptions& o) {
  post::PostprocessOptions post;
  post.seed = o.seed;
  post.shortcut = !o.noShortcut;
  post.coordinate = !o.noCoordination;
  const geometry::World& world = *problem.linked.world;
  post.limits = [&world](geometry::RobotId robot) { return post::declaredLimits(world.robot(robot)); };
  Timer postTimer;
  post::Trajectories t = post::postprocess(problem.linked.world, solution, post);
  const double postSeconds = postTimer.seconds();
  fmt::print(
      "trajectories: path length {:.2f} -> {:.2f} after shortcuts; makespan {:.1f} s sequential, {:.1f} s "
      "coordinated; fine check {} ({} samples{})\n",
      t.pathLengthBefore, t.pathLengthAfter, t.makespanSequential, t.makespanCoordinated,
      t.check.ok ? "collision-free" : "FAILED", t.check.samples,
      t.check.resolution > 0.0 ? fmt::format(", no point moving more than {:.3f} m between two", t.check.resolution)
                               : fmt::format(" every {:.4f} s", t.check.timeStep));
  for (const auto& c : t.check.collisions) fmt::print("  collision: {}\n", c);
  for (const auto& n : t.notes) fmt::print("  note: {}\n", n);
  if (!o.quiet) fmt::print("time: post-processing {:.3f} s\n", postSeconds);
  return t;
}

// --out (plan.txt, result.json and a trajectory-<name>.csv per track) and --html.
void writeOutputs(const SolveOptions& o, const hybrid::HybridProblem& problem, const hybrid::PlannerResult& r,
                  const post::SolveReport& report) {
  if (!o.out.empty()) {
    const std::filesystem::path dir(o.out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError(SourceLocation{o.out, 0, 0}, "cannot create the folder: " + ec.message());
    if (r.solution) post::writePlanFile(dir / "plan.txt", r.plan);
    post::writeResultJson(dir / "result.json", problem.world(), report);
    std::size_t csvFiles = 0;
    if (report.trajectories)
      csvFiles = post::writeTrajectoryCsvFiles(dir, problem.world(), *report.trajectories).size();
    if (!o.quiet)
      fmt::print("wrote {}{}{}\n", r.solution ? (dir / "plan.txt").string() + ", " : "", (dir / "result.json").string(),
                 csvFiles ? fmt::format(" and {} trajectory-<name>.csv", csvFiles) : "");
  }
  if (!o.html.empty()) {
    io::writeViewHtml(o.html, problem.world(), post::viewContentOf(problem.world(), report));
    if (!o.quiet) fmt::print("wrote {}\n", o.html);
  }
}

int exitCodeOf(const hybrid::PlannerResult& r, const std::optional<post::Trajectories>& trajectories) {
  if (trajectories && !trajectories->check.ok) {
    fmt::print(stderr,
               "error: the final trajectories collide (fine check above); the plan is written, but do not execute "
               "these trajectories (--certify proves every roadmap edge free of the static world, at about 4x the "
               "search time)\n");
    return toInt(ExitCode::kTrajectoryCollision);
  }
  switch (r.status) {
    case hybrid::PlannerResult::Status::kSolved: return toInt(ExitCode::kSuccess);
    case hybrid::PlannerResult::Status::kSolvedUncertified:
      fmt::print(stderr,
                 "error: a motion of the plan is not proven free of the static world (the fine check above passed; "
                 "--certify proves every roadmap edge as the roadmaps grow)\n");
      return toInt(ExitCode::kPlanNotCertified);
    case hybrid::PlannerResult::Status::kUnsolvable: return toInt(ExitCode::kUnsolvable);
    case hybrid::PlannerResult::Status::kLimit: return toInt(ExitCode::kLimitReached);
  }
  return toInt(ExitCode::kInternalError);
}

}  // namespace

std::shared_ptr<const hybrid::KeptRoadmaps> readRoadmapsOption(const std::string& file, bool mustExist, bool quiet) {
  if (file.empty()) return nullptr;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    if (mustExist)
      throw InputError(SourceLocation{file}, "no such roadmaps file (`asymov solve --roadmaps FILE` writes one)");
    if (!quiet) fmt::print("kept roadmaps: {} does not exist yet: starting empty\n", file);
    return nullptr;
  }
  Timer timer;
  auto kept = std::make_shared<const hybrid::KeptRoadmaps>(hybrid::readKeptRoadmaps(file));
  if (!quiet) fmt::print("kept roadmaps: read {} ({}) in {:.3f} s\n", file, keptSummary(*kept), timer.seconds());
  return kept;
}

int runSolve(const SolveOptions& o) {
  const auto linksFile = findLinksFile(o.problem);
  auto shared = hybrid::HybridProblem::share(hybrid::HybridProblem::load(linksFile));
  const hybrid::HybridProblem& problem = *shared;
  hybrid::PlannerOptions options = toPlannerOptions(o);
  options.geometry.kept = readRoadmapsOption(o.roadmaps, false, o.quiet);
  const bool terminal = !o.quiet && isatty(STDERR_FILENO);
  if (terminal) {
    options.progress = [](const hybrid::PlannerOptions::Progress& p) {
      fmt::print(stderr, "\r{:7.2f} s  {:6} steps  front {:5} states  {:6} roadmap nodes  best h {:3}   ", p.seconds,
                 p.steps, p.states, p.nodes, p.bestHeuristic);
    };
  }
  hybrid::HybridPlanner planner(shared, options);
  hybrid::PlannerResult r = planner.solve();
  if (terminal) fmt::print(stderr, "\r{:80}\r", "");
  printSearchResult(r, o.quiet);
  if (!o.roadmaps.empty()) writeRoadmaps(o.roadmaps, planner.model(), o.quiet);
  std::optional<post::Trajectories> trajectories;
  if (r.solution) trajectories = postprocessSolution(problem, *r.solution, o);
  post::SolveReport report;
  report.linksFile = linksFile.string();
  report.worldFile = problem.links().world.string();
  report.domainFile = problem.links().domain.string();
  report.problemFile = problem.links().problem.string();
  report.seed = o.seed;
  report.heuristic = o.heuristic;
  report.strategy = o.strategy;
  report.learning = options.learning;
  report.result = &r;
  report.trajectories = trajectories ? &*trajectories : nullptr;
  if (!o.html.empty()) report.roadmaps = planner.model().drawings();  // the page's toggles
  writeOutputs(o, problem, r, report);
  return exitCodeOf(r, trajectories);
}

}  // namespace asymov::cli
