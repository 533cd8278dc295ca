#include <pfem/core/input.h>
#include <pfem/core/version.h>
#include <pfem/io/checkpoint.h>
#include <pfem/io/collective.h>
#include <pfem/io/run_files.h>

#include <deal.II/base/mpi.templates.h>
#include <deal.II/base/utilities.h>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace pfem
{
  namespace
  {
    namespace fs = std::filesystem;

    /// FNV-1a, 64 bits, of a file's bytes, in hex; "unreadable" if it
    /// cannot be read.
    std::string
      content_hash(const std::string &file)
    {
      std::ifstream in(file, std::ios::binary);
      if (!in)
        return "unreadable";
      std::uint64_t hash = 14695981039346656037ull;
      char          buffer[1 << 16];
      while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0)
        {
          for (std::streamsize i = 0; i < in.gcount(); ++i)
            {
              hash ^= static_cast<unsigned char>(buffer[i]);
              hash *= 1099511628211ull;
            }
          if (!in)
            break;
        }
      std::ostringstream s;
      s << std::hex << std::setw(16) << std::setfill('0') << hash;
      return s.str();
    }

    bool
      free_at_resume(const std::string &path)
    {
      for (const auto &free : entries_free_at_resume())
        if (free.back() == '/' ? path.rfind(free, 0) == 0 : path == free)
          return true;
      return false;
    }

    /// "path" -> "value" of a fingerprint, and the order of the paths.
    std::vector<std::pair<std::string, std::string>>
      parse_fingerprint(const std::string &text)
    {
      std::vector<std::pair<std::string, std::string>> entries;
      std::istringstream                               in(text);
      std::string                                      line;
      while (std::getline(in, line))
        {
          const auto eq = line.find(" = ");
          if (eq != std::string::npos)
            entries.emplace_back(line.substr(0, eq), line.substr(eq + 3));
        }
      return entries;
    }

    std::string
      host_name()
    {
      char name[256] = {};
      if (gethostname(name, sizeof(name) - 1) != 0)
        return "unknown";
      return name;
    }

    /// The file's "key value" lines.
    std::map<std::string, std::string>
      read_keys(const std::string &file)
    {
      std::map<std::string, std::string> keys;
      std::ifstream                      in(file);
      std::string                        line;
      while (std::getline(in, line))
        {
          const auto space = line.find(' ');
          if (space != std::string::npos)
            keys[line.substr(0, space)] = line.substr(space + 1);
        }
      return keys;
    }

    /// A file of an earlier run in an output directory.
    bool
      belongs_to_a_run(const std::string &name, const std::string &base)
    {
      // temporaries (name.tmp, checkpoint.tmp.h5) are overwritten before
      // they are read; they are nobody's result
      const bool temporary =
        name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0;
      // the earlier runs kept aside (.previous, .previous-2, ...)
      if (name.rfind(base + ".previous", 0) == 0 || name == ".pfem.lock" ||
          temporary || name == "checkpoint.tmp.h5")
        return false;
      if (name.rfind(base, 0) == 0 && name.size() > base.size() &&
          (name[base.size()] == '.' || name[base.size()] == '_'))
        return true;
      return name.rfind("checkpoint-", 0) == 0;
    }

    /// A Mesh file entry's file: relative names are taken from the input's
    /// directory (absolute, normalised).
    std::string
      mesh_file(const std::string &value, const std::string &input_directory)
    {
      const fs::path file(value);
      if (file.is_absolute())
        return value;
      return fs::absolute(fs::path(input_directory) / file)
        .lexically_normal()
        .string();
    }
  } // namespace

  const std::vector<std::string> &
    entries_free_at_resume()
  {
    static const std::vector<std::string> free = {"Time/End time",
                                                  "Time/Time step",
                                                  "Time/Minimum time step",
                                                  "Newton/",
                                                  "Checkpoint/",
                                                  "Output/Directory",
                                                  "Output/Interval",
                                                  "Output/Time interval",
                                                  "Output/Write VTU",
                                                  "Output/Print timings",
                                                  "Output/Progress"};
    return free;
  }

  std::string
    run_fingerprint(const ParameterHandler &prm,
                    const std::string      &input_directory)
  {
    std::ostringstream printed;
    prm.print_parameters(printed, ParameterHandler::ShortPRM);
    std::istringstream       in(printed.str());
    std::vector<std::string> path;
    std::string              line, result;
    while (std::getline(in, line))
      {
        line = Utilities::trim(line);
        if (line.rfind("subsection ", 0) == 0)
          path.push_back(Utilities::trim(line.substr(11)));
        else if (line == "end" && !path.empty())
          path.pop_back();
        else if (line.rfind("set ", 0) == 0)
          {
            const auto eq = line.find('=');
            if (eq == std::string::npos)
              continue;
            std::string entry;
            for (const auto &p : path)
              entry += p + "/";
            const std::string name = Utilities::trim(line.substr(4, eq - 4));
            entry += name;
            if (free_at_resume(entry))
              continue;
            const std::string value = Utilities::trim(line.substr(eq + 1));
            result += entry + " = " + value + "\n";
            if (name == "Mesh file" && !value.empty())
              {
                result += entry + " (content) = " +
                          content_hash(mesh_file(value, input_directory)) +
                          "\n";
              }
          }
      }
    return result;
  }

  std::string
    fingerprint_difference(const std::string &theirs,
                           const std::string &ours,
                           const std::string &defaults)
  {
    const auto                         a = parse_fingerprint(theirs);
    const auto                         b = parse_fingerprint(ours);
    const auto                         d = parse_fingerprint(defaults);
    std::map<std::string, std::string> mine(b.begin(), b.end());
    std::map<std::string, std::string> other(a.begin(), a.end());
    std::map<std::string, std::string> default_of(d.begin(), d.end());
    const auto shown      = [](const std::string &v) { return "'" + v + "'"; };
    const auto at_default = [&](const std::string &entry,
                                const std::string &value) {
      const auto it = default_of.find(entry);
      return it != default_of.end() && it->second == value;
    };
    for (const auto &[entry, value] : a)
      {
        const auto it = mine.find(entry);
        if (it == mine.end() && at_default(entry, value))
          continue;
        if (it == mine.end())
          return "entry '" + entry + "' is " + shown(value) +
                 " there and not in this input";
        if (it->second != value)
          return "entry '" + entry + "' is " + shown(value) + " there and " +
                 shown(it->second) + " in this input";
      }
    for (const auto &[entry, value] : b)
      if (other.find(entry) == other.end() && !at_default(entry, value))
        return "entry '" + entry + "' is " + shown(value) +
               " in this input and not there";
    return "";
  }

  OutputDirectoryLock::OutputDirectoryLock(const MPI_Comm     comm,
                                           const std::string &directory)
      : lock_file(directory + "/.pfem.lock")
  {
    notice = on_root_collectively(comm, [&]() -> std::string {
      std::error_code error;
      fs::create_directories(directory, error);
      if (error || !fs::is_directory(directory))
        throw std::runtime_error(
          "cannot create the output directory '" + directory +
          "': " + (error ? error.message() : "a file of that name exists"));
      std::string said;
      for (int attempt = 0; attempt < 2; ++attempt)
        {
          const int fd =
            ::open(lock_file.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
          if (fd >= 0)
            {
              std::ostringstream content;
              const std::time_t  now = std::time(nullptr);
              char               when[64];
              std::strftime(when,
                            sizeof(when),
                            "%Y-%m-%d %H:%M:%S UTC",
                            std::gmtime(&now));
              content << "host " << host_name() << "\npid " << getpid()
                      << "\nstarted " << when << "\n";
              const std::string text = content.str();
              const bool        ok =
                ::write(fd, text.data(), text.size()) == ssize_t(text.size());
              ::close(fd);
              if (!ok)
                {
                  ::unlink(lock_file.c_str());
                  throw std::runtime_error("cannot write the lock file '" +
                                           lock_file +
                                           "': " + std::strerror(errno));
                }
              return said;
            }
          if (errno != EEXIST)
            throw std::runtime_error("cannot create the lock file '" +
                                     lock_file + "': " + std::strerror(errno));
          // someone holds it: alive, or a run that was killed?
          auto              keys = read_keys(lock_file);
          const std::string host = keys["host"], pid_text = keys["pid"];
          long              pid = 0;
          try
            {
              pid = std::stol(pid_text);
            }
          catch (const std::exception &)
            {
              pid = 0;
            }
          const bool here  = host == host_name();
          const bool stale = here && pid > 0 && pid != getpid() &&
                             ::kill(pid_t(pid), 0) != 0 && errno == ESRCH;
          if (!stale)
            throw std::runtime_error(
              "the output directory '" + directory +
              "' is in use by another pfem run (process " + pid_text +
              " on host " + host + ", started " + keys["started"] +
              "): two runs in one directory would overwrite each other's "
              "files. Set another Output/Directory, or, if that run is "
              "gone, delete " +
              lock_file);
          said = "took over the stale lock " + lock_file + " of process " +
                 pid_text + ", which no longer runs";
          ::unlink(lock_file.c_str());
        }
      throw std::runtime_error("cannot take the lock file '" + lock_file + "'");
    });
    held   = Utilities::MPI::this_mpi_process(comm) == 0;
  }

  OutputDirectoryLock::~OutputDirectoryLock()
  {
    if (held)
      ::unlink(lock_file.c_str());
  }

  std::string
    move_earlier_run_aside(const MPI_Comm     comm,
                           const std::string &directory,
                           const std::string &base,
                           const std::string &fingerprint,
                           const std::string &defaults)
  {
    return on_root_collectively(comm, [&]() -> std::string {
      const fs::path previous = fs::path(directory) / (base + ".previous");
      std::vector<fs::path> earlier;
      std::error_code       error;
      for (const auto &entry : fs::directory_iterator(directory, error))
        if (belongs_to_a_run(entry.path().filename().string(), base))
          earlier.push_back(entry.path());
      std::string said;
      if (!earlier.empty())
        {
          std::string theirs;
          {
            std::ifstream      in(fs::path(directory) / (base + ".run"));
            std::ostringstream text;
            text << in.rdbuf();
            theirs = text.str();
          }
          // the checkpoint of a run that did not finish is never removed:
          // the .previous that holds one is kept under the first free
          // .previous-N (a finished run's are rotated out, or every run of
          // a study would keep a copy)
          bool has_checkpoint = false;
          if (fs::is_directory(previous, error) &&
              !fs::exists(finished_marker(previous.string(), base), error))
            for (const auto &entry :
                 fs::recursive_directory_iterator(previous, error))
              has_checkpoint =
                has_checkpoint ||
                entry.path().filename().string().rfind("checkpoint-", 0) == 0;
          if (has_checkpoint)
            {
              fs::path kept;
              for (unsigned int n = 2;; ++n)
                {
                  kept = fs::path(directory) /
                         (base + ".previous-" + std::to_string(n));
                  if (!fs::exists(kept, error))
                    break;
                }
              fs::rename(previous, kept, error);
              if (error)
                throw std::runtime_error("cannot move '" + previous.string() +
                                         "' to '" + kept.string() +
                                         "': " + error.message());
              said = "kept the files of an even earlier run, which did not "
                     "finish and hold its checkpoint, in " +
                     kept.string() + "/";
            }
          fs::remove_all(previous, error);
          fs::create_directory(previous, error);
          if (error)
            throw std::runtime_error(
              "cannot create '" + previous.string() +
              "' for the files of the earlier run: " + error.message());
          for (const auto &file : earlier)
            {
              fs::rename(file, previous / file.filename(), error);
              if (error)
                throw std::runtime_error("cannot move '" + file.string() +
                                         "' to '" + previous.string() +
                                         "': " + error.message());
            }
          const std::string difference =
            theirs.empty() ?
              std::string("not recorded") :
              fingerprint_difference(theirs, fingerprint, defaults);
          if (!difference.empty())
            said = (said.empty() ? "" : said + "; ") + "moved the " +
                   std::to_string(earlier.size()) +
                   " files of an earlier run with another input (" +
                   difference + ") to " + previous.string() + "/";
        }
      // this run's inputs, beside its outputs
      write_text_file(directory + "/" + base + ".run", fingerprint);
      return said;
    });
  }

  void
    write_text_file(const std::string &file, const std::string &text)
  {
    errno = 0;
    std::ofstream out(file);
    out << text;
    out.close();
    if (!out)
      throw std::runtime_error(
        "cannot write '" + file +
        "': " + (errno != 0 ? std::strerror(errno) : "write error"));
  }

  std::string
    finished_marker(const std::string &directory, const std::string &base)
  {
    return directory + "/" + base + ".finished";
  }

  void
    refuse_over_unfinished_run(const MPI_Comm     comm,
                               const std::string &directory,
                               const std::string &base)
  {
    const std::string unfinished =
      on_root_collectively(comm, [&]() -> std::string {
        const std::string newest = newest_checkpoint(directory);
        if (newest.empty())
          return "";
        // checkpoints are not named by run: the newest one is a finished
        // run's when some run's mark (<any base>.finished) is at least as
        // new (a resumed run removes its mark, then checkpoints again)
        std::error_code error;
        const auto      written = fs::last_write_time(newest, error);
        for (const auto &entry : fs::directory_iterator(directory, error))
          {
            const std::string name = entry.path().filename().string();
            if (name.size() > 9 &&
                name.compare(name.size() - 9, 9, ".finished") == 0 &&
                fs::last_write_time(entry.path(), error) >= written)
              return "";
          }
        return fs::path(newest).filename().string();
      });
    if (!unfinished.empty())
      throw InputError("Output/Directory",
                       "'" + directory + "' holds " + unfinished +
                         ", the checkpoint of a run that did not finish "
                         "(stopped by a signal, failed or killed; it wrote "
                         "no " +
                         base +
                         ".finished). Continue it with --resume, or start "
                         "anew with --restart (its files are then moved to " +
                         directory + "/" + base +
                         ".previous/), or write into another "
                         "Output/Directory");
  }

  void
    mark_run_finished(const std::string &directory,
                      const std::string &base,
                      const bool         finished,
                      const std::string &how)
  {
    std::error_code error;
    if (!finished)
      {
        fs::remove(finished_marker(directory, base), error);
        return;
      }
    try
      {
        write_text_file(finished_marker(directory, base), how);
      }
    catch (const std::runtime_error &)
      {
        // unmarked: the next fresh run asks for --restart
      }
  }

  std::string
    input_copy(const ParameterHandler &prm, const std::string &input_directory)
  {
    std::ostringstream printed;
    prm.print_parameters(printed, ParameterHandler::ShortPRM);
    std::ostringstream out;
    out << "# The complete input of a run, written by " << version_line()
        << ": every entry\n"
        << "# with the value the run used (its file's, the included files',\n"
        << "# the command line's --set, the defaults). Run it again with\n"
        << "#   pfem <this file>\n";
    std::istringstream in(printed.str());
    std::string        line;
    while (std::getline(in, line))
      {
        const std::string entry = Utilities::trim(line);
        const auto        eq    = entry.find('=');
        if (entry.rfind("set Mesh file", 0) == 0 && eq != std::string::npos)
          {
            const std::string value = Utilities::trim(entry.substr(eq + 1));
            if (!value.empty())
              line = line.substr(0, line.find('=') + 1) + " " +
                     mesh_file(value, input_directory);
          }
        out << line << "\n";
      }
    return out.str();
  }

  void
    write_input_copy(const MPI_Comm     comm,
                     const std::string &directory,
                     const std::string &base,
                     const std::string &text)
  {
    on_root_collectively(comm, [&]() -> std::string {
      write_text_file(directory + "/" + base + ".input.prm", text);
      return "";
    });
  }
} // namespace pfem
