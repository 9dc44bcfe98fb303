#include <capsule/base/stop_request.h>

#include <csignal>
#include <cstdlib>

namespace Capsule
{
  namespace
  {
    volatile std::sig_atomic_t received = 0;

    using Handler        = void (*)(int);
    Handler previous_int = SIG_DFL, previous_term = SIG_DFL;

    extern "C" void
    record(const int signal)
    {
      if (received != 0)
        std::_Exit(128 + signal);
      received = signal;
    }
  } // namespace



  StopRequest::StopRequest()
  {
    received      = 0;
    previous_int  = std::signal(SIGINT, record);
    previous_term = std::signal(SIGTERM, record);
  }



  StopRequest::~StopRequest()
  {
    std::signal(SIGINT, previous_int);
    std::signal(SIGTERM, previous_term);
  }



  int
  StopRequest::signal()
  {
    return received;
  }



  const char *
  StopRequest::name(const int signal)
  {
    return signal == SIGINT  ? "SIGINT" :
           signal == SIGTERM ? "SIGTERM" :
                               "no signal";
  }
} // namespace Capsule
