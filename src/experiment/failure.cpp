#include "experiment/failure.hpp"

#include <new>
#include <stdexcept>

namespace shm::experiment {

std::string encodeFailure(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::bad_alloc&) {
    return "memory:";
  } catch (const std::logic_error& x) {
    return std::string("internal:") + x.what();
  } catch (const std::exception& x) {
    return std::string("error:") + x.what();
  } catch (...) {
    return "internal:unknown exception";
  }
}

void rethrowFailure(const std::string& encoded) {
  const size_t colon = encoded.find(':');
  const std::string family = encoded.substr(0, colon), message = encoded.substr(colon + 1);
  if (family == "memory") throw std::bad_alloc();
  if (family == "internal") throw std::logic_error(message);
  throw std::runtime_error(message);
}

}  // namespace shm::experiment
