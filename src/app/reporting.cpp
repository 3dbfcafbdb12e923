#include <iostream>

#include "app/commands.h"

namespace swoop::app {

int run_reporting_errors(const char* name, const std::function<void()>& body) {
  try {
    body();
    return 0;
  } catch (const Error& e) {
    std::cerr << "swoop " << name << ": error (" << kErrorCodeNames.name(e.code()) << "): " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "swoop " << name << ": error: " << e.what() << "\n";
  }
  return 2;
}

}  // namespace swoop::app
