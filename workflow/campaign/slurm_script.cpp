#include "workflow/campaign/slurm_script.hpp"

#include "io/atomic_file.hpp"
#include "workflow/campaign/case_naming.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <sys/stat.h>

namespace sfrdem::workflow::campaign {

namespace fs = std::filesystem;

namespace {

// A single-quoted shell word.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

std::string slurm_time(double seconds) {
  // Half as much again as the estimate, and ten minutes for the packing file and the report; at
  // least an hour. The estimate is this machine's speed: a cluster node may differ.
  const long total = std::max(3600L, static_cast<long>(std::ceil(seconds * 1.5 + 600.0)));
  const long days = total / 86400, hours = total % 86400 / 3600, minutes = total % 3600 / 60;
  return days > 0 ? fmt::format("{}-{:02d}:{:02d}:00", days, hours, minutes) : fmt::format("{:02d}:{:02d}:00", hours, minutes);
}

void write_text(const std::string& path, const std::string& text, bool executable) {
  io::write_atomically(path, [&](std::ostream& o) { o << text; });
  if (executable) ::chmod(path.c_str(), 0755);
}

std::string sweep_script(const Campaign& campaign, const std::string& root, const SlurmSettings& s,
                         std::size_t first_wave) {
  std::string cases;
  for (const auto& c : campaign.cases) {
    const std::string parameters = describe_settings(c.settings);
    cases += fmt::format("#   {}  {}{}\n", c.id, parameters.empty() ? "(the base scene)" : parameters,
                         c.packing_from.empty() ? "" : " [starts from the packing of " + c.packing_from + "]");
  }
  std::string out = "#!/bin/bash\n";
  out += fmt::format("# Slurm job array for campaign '{}' ({} cases), written by `sfrdem sweep --emit-slurm`.\n",
                     campaign.spec.name, campaign.cases.size());
  out += "# One array task runs one case: `sfrdem run scenes/<id>.json` into cases/<id>, continuing from its\n"
         "# checkpoint when it has one and skipping it when it has finished. The cases come from the list\n"
         "# file given as the first argument (default cases.txt). Submit everything with ./submit.sh;\n"
         "# submitting it again continues whatever was interrupted (at the time limit Slurm sends SIGTERM and\n"
         "# the case checkpoints). A case that failed (physics failure) is run again only with RETRY_FAILED=1.\n"
         "#\n# The cases:\n" +
         cases + "#\n";
  out += fmt::format("#SBATCH --job-name={}\n", campaign.spec.name);
  out += fmt::format("#SBATCH --array=0-{}\n", first_wave - 1);
  out += "#SBATCH --ntasks=1\n";
  out += fmt::format("#SBATCH --cpus-per-task={}\n", s.threads);
  if (s.case_seconds > 0) {
    out += "# --time: 1.5 times the longest case's estimate at the throughput measured where this was written, plus\n"
           "# 10 minutes; adjust it for the cluster's nodes (a case cut off at the limit checkpoints and continues\n"
           "# when submitted again).\n";
    out += fmt::format("#SBATCH --time={}\n", slurm_time(s.case_seconds));
  }
  out += fmt::format("#SBATCH --chdir={}\n", root);
  out += "#SBATCH --output=logs/slurm-%A_%a.out\n\n";
  out += "set -euo pipefail\n";
  out += fmt::format("SFRDEM=${{SFRDEM:-{}}}\n", quoted(s.program));
  out += fmt::format("cd {}\n", quoted(root));
  out += R"SH(LIST=${1:-cases.txt}
TASK=${SLURM_ARRAY_TASK_ID:?run this script with sbatch, as a job array}
ID=$(sed -n "$((TASK + 1))p" "$LIST")
if [ -z "$ID" ]; then
  echo "sweep.slurm: $LIST has no case for array task $TASK" >&2
  exit 2
fi
SCENE="scenes/$ID.json"
OUT="cases/$ID"
)SH";
  out += fmt::format("THREADS=${{SLURM_CPUS_PER_TASK:-{}}}\n", s.threads);
  out += R"SH(STATUS=""
if [ -f "$OUT/manifest.json" ]; then
  STATUS=$(sed -n 's/^  "status": "\(.*\)",\{0,1\}$/\1/p' "$OUT/manifest.json")
fi
case "$STATUS" in
  finished)
    echo "case $ID has finished already"
    exit 0 ;;
  failed*)
    if [ "${RETRY_FAILED:-0}" != 1 ]; then
      echo "case $ID failed before ($STATUS); not retried without RETRY_FAILED=1" >&2
      exit 3
    fi ;;
esac
echo "case $ID on $(hostname) with $THREADS threads"
if [ -f "$OUT/manifest.json" ] && [ -f "$OUT/checkpoint.bin" ] && [ "${STATUS#failed}" = "$STATUS" ]; then
  exec "$SFRDEM" run "$SCENE" --resume "$OUT" --threads "$THREADS"
elif [ -d "$OUT" ]; then
  exec "$SFRDEM" run "$SCENE" --out "$OUT" --threads "$THREADS" --force
else
  exec "$SFRDEM" run "$SCENE" --out "$OUT" --threads "$THREADS"
fi
)SH";
  return out;
}

std::string submit_script(const Campaign& campaign, const std::string& root, const SlurmSettings& s,
                          std::size_t second_wave) {
  std::string out = "#!/bin/bash\n";
  out += fmt::format("# Submits campaign '{}': the cases that make their own packing as one job array,\n", campaign.spec.name);
  if (second_wave)
    out += "# the cases that start from another's packing as a second array once every task of the first has\n"
           "# succeeded (--dependency=afterok; cancelled if one fails),\n";
  out += "# and a last job that gathers campaign.json and report.md once every case has ended.\n";
  out += "set -euo pipefail\n";
  out += fmt::format("cd {}\n", quoted(root));
  out += fmt::format("SFRDEM=${{SFRDEM:-{}}}\n", quoted(s.program));
  out += "mkdir -p logs\n";
  out += "first=$(sbatch --parsable sweep.slurm cases.txt)\nfirst=${first%%;*}\necho \"cases: job array $first\"\n";
  std::string after = "$first";
  if (second_wave) {
    // A case of the first array that fails leaves its packing unmade: the second array is then
    // cancelled (and the report runs), rather than left pending in the queue for ever.
    out += fmt::format("second=$(sbatch --parsable --array=0-{} --dependency=afterok:$first --kill-on-invalid-dep=yes "
                       "sweep.slurm "
                       "cases-shared-packing.txt)\nsecond=${{second%%;*}}\n"
                       "echo \"cases on shared packings: job array $second (after $first)\"\n",
                       second_wave - 1);
    after += ":$second";
  }
  out += fmt::format("report=$(sbatch --parsable --dependency=afterany:{} --job-name={}-report --chdir={} "
                     "--output=logs/slurm-report-%j.out --wrap=\"\\\"$SFRDEM\\\" sweep {} --out {} --report-only\")\n",
                     after, campaign.spec.name, quoted(root), quoted(s.campaign_file), quoted(root));
  out += "echo \"report: job ${report%%;*}\"\n";
  return out;
}

}  // namespace

void write_slurm_files(const Campaign& campaign, const CampaignLayout& layout, const SlurmSettings& settings) {
  const std::string root = fs::absolute(layout.root).lexically_normal().string();
  std::string first, second;
  std::size_t first_count = 0, second_count = 0;
  for (const auto& c : campaign.cases) {
    if (c.packing_from.empty()) {
      first += c.id + "\n";
      ++first_count;
    } else {
      second += c.id + "\n";
      ++second_count;
    }
  }
  fs::create_directories(fs::path(root) / "logs");
  write_text(root + "/cases.txt", first, false);
  if (second_count) write_text(root + "/cases-shared-packing.txt", second, false);
  else fs::remove(root + "/cases-shared-packing.txt");
  write_text(root + "/sweep.slurm", sweep_script(campaign, root, settings, first_count), true);
  write_text(root + "/submit.sh", submit_script(campaign, root, settings, second_count), true);
}

}  // namespace sfrdem::workflow::campaign
