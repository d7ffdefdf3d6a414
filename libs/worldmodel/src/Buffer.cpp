#include "knowteam/worldmodel/Buffer.hpp"

#include <cstdlib>
#include <cxxabi.h>
#include <memory>

#include "knowteam/core/Error.hpp"

namespace knowteam::worldmodel {

namespace detail {
std::string demangle(const char* mangled) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(
      abi::__cxa_demangle(mangled, nullptr, nullptr, &status), std::free);
  return status == 0 && name ? std::string(name.get()) : std::string(mangled);
}
}  // namespace detail

BufferBase::BufferBase(std::string name, std::string valueType, std::size_t capacity,
                       Duration maxAge)
    : name_(std::move(name)),
      valueType_(std::move(valueType)),
      capacity_(capacity),
      maxAge_(maxAge) {
  if (capacity_ == 0) {
    throw InputError("buffer '" + name_ + "': capacity must be at least 1",
                     Location::ofElement("buffer " + name_));
  }
  if (maxAge_ < Duration::zero()) {
    throw InputError("buffer '" + name_ + "': the maximum age must not be negative",
                     Location::ofElement("buffer " + name_));
  }
}

void throwTypeMismatch(const BufferBase& buffer, const std::string& requested) {
  throw StateError("buffer '" + buffer.name() + "' holds values of type " + buffer.valueType() +
                       ", not " + requested,
                   Location::ofElement("buffer " + buffer.name()));
}

}  // namespace knowteam::worldmodel
