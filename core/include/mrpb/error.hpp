// The one exception type of the host. Messages name the file (and line or field) and say what
// was expected, so a user can fix their input from the message alone.
#pragma once

#include <stdexcept>
#include <string>

namespace mrpb {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mrpb
