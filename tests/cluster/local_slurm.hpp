#pragma once
// A single-node Slurm cluster of the test's own: munged, slurmctld and slurmd started in a folder of
// their own (key, sockets, state, spool, logs, pid files), on free ports, with a slurm.conf (and a
// cgroup.conf beside it) that the clients find through SLURM_CONF; stopped by their process ids.
// Nothing of the machine's own /etc/slurm or /etc/munge is read or touched, so it runs beside a real
// installation too, and in a chroot.
// Debian's packages slurmctld, slurmd, slurm-client and munge (tools/setup.sh installs them).
#include "program_support.hpp"

#include <arpa/inet.h>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <netinet/in.h>
#include <pwd.h>
#include <random>
#include <string>
#include <sys/socket.h>
#include <unistd.h>
#include <vector>

namespace sfrdem::testing {

class LocalSlurm {
 public:
  // The daemons and clients the cluster needs, where Debian installs them.
  static std::vector<std::string> missing_programs() {
    std::vector<std::string> missing;
    for (const char* p : {"/usr/sbin/munged", "/usr/sbin/slurmctld", "/usr/sbin/slurmd", "/usr/bin/sbatch",
                          "/usr/bin/squeue", "/usr/bin/sinfo"})
      if (!std::filesystem::exists(p)) missing.push_back(p);
    return missing;
  }

  // In a folder of its own under /tmp, made by mkdtemp: munged refuses a key, socket or seed whose
  // folder, or any folder above it, others may write without the sticky bit, whatever the umask or
  // TMPDIR of the test would have made.
  LocalSlurm() : dir_(private_folder()) {
    std::filesystem::create_directories(dir_ + "/state");
    std::filesystem::create_directories(dir_ + "/spool");
    write_key();
    run("/usr/sbin/munged", {"--key-file=" + dir_ + "/munge.key", "--socket=" + socket(),
                             "--pid-file=" + dir_ + "/munged.pid", "--seed-file=" + dir_ + "/munge.seed",
                             "--log-file=" + dir_ + "/munged.log"});
    write_config();
    run("/usr/sbin/slurmctld", {});
    run("/usr/sbin/slurmd", {"-N", "localhost"});
    up_ = wait_until([&] { return client("/usr/bin/sinfo", {"-h", "-o", "%T"}).output == "idle\n"; }, 60.0, kPoll);
  }
  ~LocalSlurm() {
    for (const char* daemon : {"slurmd", "slurmctld", "munged"}) stop(dir_ + "/" + daemon + ".pid");
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  LocalSlurm(const LocalSlurm&) = delete;
  LocalSlurm& operator=(const LocalSlurm&) = delete;

  // Whether the node came up idle within a minute.
  bool up() const { return up_; }
  // What a client of this cluster needs in its environment.
  std::string environment() const { return "SLURM_CONF=" + dir_ + "/slurm.conf"; }
  ProgramResult client(const std::string& program, const std::vector<std::string>& args) const {
    return run_program(program, args, {environment()});
  }
  // Whether every job has left the queue within `seconds`.
  bool wait_for_empty_queue(double seconds) const {
    return wait_until([&] {
      const ProgramResult q = client("/usr/bin/squeue", {"-h", "-o", "%i"});
      return q.exit_code == 0 && q.output.empty();
    }, seconds, kPoll);
  }
  // The daemons' logs, for a failure message.
  std::string logs() const {
    std::string out;
    for (const char* log : {"munged.log", "slurmctld.log", "slurmd.log"}) {
      const std::string path = dir_ + "/" + log;
      out += std::string("== ") + log + "\n" + (std::filesystem::exists(path) ? read_text(path) : "(none)\n");
    }
    return out;
  }

 private:
  // Seconds between two questions to the cluster: each starts a client program.
  static constexpr double kPoll = 0.25;

  std::string socket() const { return dir_ + "/munge.socket"; }

  static std::string private_folder() {
    std::string pattern = "/tmp/sfrdem-slurm-XXXXXX";
    if (!::mkdtemp(pattern.data())) ADD_FAILURE() << "cannot make a private folder in /tmp";
    // Others may enter it (a socket's clients must) but not write into it.
    namespace fs = std::filesystem;
    fs::permissions(pattern, fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec);
    return pattern;
  }

  // Each daemon forks into the background and its first process exits once it is ready.
  void run(const std::string& daemon, const std::vector<std::string>& args) const {
    const ProgramResult r = run_program(daemon, args, {environment()});
    EXPECT_EQ(r.exit_code, 0) << daemon << ": " << r.output;
  }

  // munged refuses a key that others may read.
  void write_key() const {
    std::random_device random;
    std::string key(1024, '\0');
    for (char& c : key) c = static_cast<char>(random() & 0xff);
    const std::string path = dir_ + "/munge.key";
    std::ofstream(path, std::ios::binary) << key;
    std::filesystem::permissions(path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  }

  static int free_port() {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    const bool bound = s >= 0 && ::bind(s, reinterpret_cast<sockaddr*>(&address), length) == 0 &&
                       ::getsockname(s, reinterpret_cast<sockaddr*>(&address), &length) == 0;
    if (s >= 0) ::close(s);
    EXPECT_TRUE(bound) << "no free port on the loopback interface";
    return ntohs(address.sin_port);
  }

  void write_config() const {
    const passwd* user = ::getpwuid(::geteuid());
    const std::string name = user ? user->pw_name : "root";
    std::ofstream conf(dir_ + "/slurm.conf");
    conf << "ClusterName=sfrdemtest\n"
         << "SlurmctldHost=localhost(127.0.0.1)\n"
         << "SlurmUser=" << name << "\nSlurmdUser=" << name << "\n"
         << "SlurmctldPort=" << free_port() << "\nSlurmdPort=" << free_port() << "\n"
         << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << socket() << "\n"
         << "StateSaveLocation=" << dir_ << "/state\nSlurmdSpoolDir=" << dir_ << "/spool\n"
         << "SlurmctldPidFile=" << dir_ << "/slurmctld.pid\nSlurmdPidFile=" << dir_ << "/slurmd.pid\n"
         << "SlurmctldLogFile=" << dir_ << "/slurmctld.log\nSlurmdLogFile=" << dir_ << "/slurmd.log\n"
         // No cgroups, no accounting: what a container or chroot without systemd allows.
         << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nMpiDefault=none\n"
         << "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
         << "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\nReturnToService=2\n"
         << "NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN\n"
         << "PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP\n";
    // slurmd sets up a cgroup plugin even when nothing uses one; autodetection fails where no cgroup
    // file system is mounted (a chroot with /sys bound but not its submounts). The v1 plugin without
    // automount starts anywhere and, with the plugins above, is never asked for a cgroup.
    std::ofstream(dir_ + "/cgroup.conf") << "CgroupPlugin=cgroup/v1\nCgroupAutomount=no\n";
  }

  static void stop(const std::string& pid_file) {
    if (!std::filesystem::exists(pid_file)) return;
    const pid_t pid = std::stoi(read_text(pid_file));
    if (pid <= 0 || ::kill(pid, SIGTERM) != 0) return;
    // A daemon is nobody's child here; where no init reaps it, it lingers as a zombie.
    const auto gone = [pid] {
      if (::kill(pid, 0) != 0) return true;
      const std::string stat = "/proc/" + std::to_string(pid) + "/stat";
      return std::filesystem::exists(stat) && read_text(stat).find(") Z ") != std::string::npos;
    };
    if (!wait_until(gone, 10.0)) ::kill(pid, SIGKILL);
  }

  std::string dir_;
  bool up_ = false;
};

}  // namespace sfrdem::testing
