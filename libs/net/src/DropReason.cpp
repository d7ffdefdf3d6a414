#include "knowteam/net/DropReason.hpp"

namespace knowteam::net {

std::string_view toString(DropReason reason) {
  switch (reason) {
    case DropReason::Truncated:
      return "truncated";
    case DropReason::BadMagic:
      return "bad-magic";
    case DropReason::UnsupportedVersion:
      return "unsupported-version";
    case DropReason::Oversized:
      return "oversized";
    case DropReason::Corrupt:
      return "corrupt";
    case DropReason::UnknownType:
      return "unknown-type";
    case DropReason::HandlerFailed:
      return "handler-failed";
  }
  return "?";
}

}  // namespace knowteam::net
