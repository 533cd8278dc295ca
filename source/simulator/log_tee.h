// The run's screen output, also written to <base>.log in the output
// directory (rank 0): what the run printed, kept beside its results. What
// is printed before the directory is known (the header) is held and
// written first when the log opens.
#pragma once

#include <fstream>
#include <streambuf>
#include <string>

namespace pfem
{
  class LogTee : public std::streambuf
  {
  public:
    explicit LogTee(std::streambuf *screen)
        : screen(screen)
    {
    }

    /// Start writing to `file` (appended to with `append`, the log of a
    /// resumed run), first what was printed so far. False when it cannot
    /// be opened (the screen output goes on without it).
    bool
      open(const std::string &file, const bool append)
    {
      log.open(file, append ? std::ios::app : std::ios::trunc);
      if (!log)
        return false;
      log << held;
      log.flush();
      held.clear();
      is_open = true;
      return true;
    }

    /// Hold nothing for a log that will not open (the ranks other than
    /// 0, which write none).
    void
      hold_nothing()
    {
      holding = false;
      held.clear();
    }

  protected:
    int
      overflow(const int c) override
    {
      if (c == traits_type::eof())
        return traits_type::not_eof(c);
      if (screen->sputc(traits_type::to_char_type(c)) == traits_type::eof())
        return traits_type::eof();
      if (is_open)
        log.put(traits_type::to_char_type(c));
      else if (holding)
        held.push_back(traits_type::to_char_type(c));
      return c;
    }

    std::streamsize
      xsputn(const char *s, const std::streamsize n) override
    {
      const std::streamsize written = screen->sputn(s, n);
      if (is_open)
        log.write(s, n);
      else if (holding)
        held.append(s, n);
      return written;
    }

    int
      sync() override
    {
      const int result = screen->pubsync();
      if (is_open)
        log.flush();
      return result;
    }

  private:
    std::streambuf *screen;
    std::ofstream   log;
    std::string     held;
    bool            is_open = false;
    bool            holding = true;
  };
} // namespace pfem
