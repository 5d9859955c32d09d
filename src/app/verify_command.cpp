// `spudsim verify`: the verification cases of src/verify/ when they are built in. The guard lets this
// file compile before and after src/verify/verify.h exists.
#include <iostream>

#include "app/commands.h"

#if __has_include("verify/verify.h")
#include "verify/verify.h"
#define SPUDSIM_HAS_VERIFY 1
#endif

namespace spudsim {

int verify_command() {
#ifdef SPUDSIM_HAS_VERIFY
  return run_verification(std::cout);
#else
  std::cout << "verification cases not built in\n";
  return 1;  // nothing was verified: do not let a script read this as a pass
#endif
}

}  // namespace spudsim
