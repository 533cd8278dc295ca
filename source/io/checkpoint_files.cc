// The checkpoint files on disk (checkpoint_internal.h): their names, the
// write that a crash or a full disk cannot turn into a broken newest
// checkpoint, which ones are kept; and the stop signals.
#include <pfem/io/checkpoint.h>

#include "checkpoint_internal.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <regex>
#include <stdexcept>
#include <unistd.h>

namespace pfem
{
  namespace
  {
    /// Step number of a checkpoint file name, or -1.
    long long
      checkpoint_step(const std::string &filename)
    {
      static const std::regex pattern("^checkpoint-([0-9]+)\\.h5$");
      std::smatch             match;
      if (!std::regex_match(filename, match, pattern))
        return -1;
      if (match[1].length() > 18)
        throw std::runtime_error("the checkpoint file name '" + filename +
                                 "' has a step number beyond 18 digits "
                                 "(not written by pfem); rename or remove "
                                 "it");
      return std::stoll(match[1]);
    }

    void
      fsync_path(const std::string &path)
    {
      const int fd = ::open(path.c_str(), O_RDONLY);
      if (fd >= 0)
        {
          ::fsync(fd);
          ::close(fd);
        }
    }

    /// Writes `bytes` to `filename` (created or truncated) and syncs it to
    /// disk; throws with the system's reason (e.g. "No space left on
    /// device") and removes the partial file when any call fails.
    void
      write_bytes(const std::string &filename, const std::vector<char> &bytes)
    {
      const int fd =
        ::open(filename.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd < 0)
        throw std::runtime_error("cannot create " + filename + ": " +
                                 std::strerror(errno));
      std::size_t done = 0;
      while (done < bytes.size())
        {
          const ssize_t n =
            ::write(fd, bytes.data() + done, bytes.size() - done);
          if (n < 0 && errno == EINTR)
            continue;
          if (n <= 0)
            {
              const std::string why = std::strerror(errno);
              ::close(fd);
              ::unlink(filename.c_str());
              throw std::runtime_error("cannot write " + filename + ": " + why);
            }
          done += n;
        }
      if (::fsync(fd) != 0 || ::close(fd) != 0)
        {
          const std::string why = std::strerror(errno);
          ::unlink(filename.c_str());
          throw std::runtime_error("cannot write " + filename + ": " + why);
        }
    }

    // A signal handler can only set a flag of this type (C++ [support.signal]).
    volatile std::sig_atomic_t stop_signal = 0;

    extern "C" void
      on_stop_signal(int signal)
    {
      stop_signal = signal;
    }
  } // namespace

  namespace checkpoint_internal
  {
    std::map<long long, std::filesystem::path>
      list_checkpoints(const std::string &directory)
    {
      std::map<long long, std::filesystem::path> found;
      std::error_code                            error;
      for (const auto &entry :
           std::filesystem::directory_iterator(directory, error))
        {
          const long long s = checkpoint_step(entry.path().filename().string());
          if (s >= 0 && entry.is_regular_file())
            found[s] = entry.path();
        }
      return found;
    }

    std::string
      checkpoint_file(const std::string &directory, const unsigned int step)
    {
      return directory + "/checkpoint-" + std::to_string(step) + ".h5";
    }

    void
      store_checkpoint(
        const std::string                                           &directory,
        const unsigned int                                           step,
        const std::function<std::vector<char>(const std::string &)> &image)
    {
      const std::string tmp  = directory + "/checkpoint.tmp.h5";
      const std::string name = checkpoint_file(directory, step);
      // on disk (synced) before the rename makes it the newest
      write_bytes(tmp, image(tmp));
      std::filesystem::rename(tmp, name);
      fsync_path(directory);
      // keep this one and the newest older one; a checkpoint of a later
      // step belongs to an abandoned run and goes too
      const auto all  = list_checkpoints(directory);
      long long  keep = -1;
      for (const auto &c : all)
        if (c.first < (long long)step)
          keep = c.first;
      for (const auto &c : all)
        if (c.first != (long long)step && c.first != keep)
          std::filesystem::remove(c.second);
    }
  } // namespace checkpoint_internal

  std::string
    newest_checkpoint(const std::string &directory)
  {
    const auto all = checkpoint_internal::list_checkpoints(directory);
    return all.empty() ? std::string() : all.rbegin()->second.string();
  }

  void
    install_stop_signal_handlers()
  {
    struct sigaction action = {};
    action.sa_handler       = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART; // let interrupted I/O calls continue
    sigaction(SIGTERM, &action, nullptr);
    sigaction(SIGINT, &action, nullptr);
    // mpirun forwards SIGUSR1 / SIGUSR2 to the ranks and then exits with
    // their status (3); SIGTERM it answers by killing the job (status 1)
    sigaction(SIGUSR1, &action, nullptr);
    sigaction(SIGUSR2, &action, nullptr);
  }

  int
    stop_signal_received()
  {
    return stop_signal;
  }
} // namespace pfem
