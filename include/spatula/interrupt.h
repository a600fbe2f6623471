#ifndef spatula_interrupt_h
#define spatula_interrupt_h

#include <csignal>

namespace spatula
{
  /**
   * SIGINT and SIGTERM ask a run to stop after the load step it is on, so
   * that history.csv and summary.json stay complete and say "interrupted".
   * A second signal ends the program at once.
   */
  namespace interrupt
  {
    inline volatile std::sig_atomic_t requested = 0;

    inline void handler(int signal)
    {
      if (requested)
        {
          std::signal(signal, SIG_DFL);
          std::raise(signal);
        }
      requested = signal;
    }

    inline void install()
    {
      std::signal(SIGINT, handler);
      std::signal(SIGTERM, handler);
    }
  } // namespace interrupt
} // namespace spatula

#endif
