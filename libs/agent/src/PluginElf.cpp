// Reads a plugin's stamp from its file as bytes: the version check comes before dlopen, which
// would run the plugin's static initialisers (C++ code built against another KnowTeam).
#include <cstring>
#include <elf.h>
#include <fstream>
#include <link.h>

#include "knowteam/agent/PluginAbi.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::agent {

namespace {

using Header = ElfW(Ehdr);
using SectionHeader = ElfW(Shdr);

constexpr unsigned char kNativeClass = sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32;
constexpr std::size_t kMaxStamp = 4096;

#if defined(__x86_64__)
constexpr unsigned kNativeMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr unsigned kNativeMachine = EM_AARCH64;
#else
constexpr unsigned kNativeMachine = EM_NONE;  // not checked
#endif

class ElfFile {
 public:
  explicit ElfFile(const std::filesystem::path& file) : file_(file), in_(file, std::ios::binary) {
    if (!in_) {
      fail("cannot be read");
    }
    size_ = std::filesystem::file_size(file);
  }

  template <typename T>
  T read(std::uint64_t offset) {
    T value{};
    if (offset > size_ || sizeof(T) > size_ - offset) {
      fail("is not a shared object (truncated ELF file)");
    }
    in_.seekg(static_cast<std::streamoff>(offset));
    in_.read(reinterpret_cast<char*>(&value), sizeof(T));
    return value;
  }

  std::string bytes(std::uint64_t offset, std::uint64_t count) {
    if (offset > size_ || count > size_ - offset) {
      fail("is not a shared object (truncated ELF file)");
    }
    std::string text(static_cast<std::size_t>(count), '\0');
    in_.seekg(static_cast<std::streamoff>(offset));
    in_.read(text.data(), static_cast<std::streamsize>(count));
    return text;
  }

  std::uint64_t size() const { return size_; }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(what, Location(file_.string()));
  }

 private:
  std::filesystem::path file_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
};

void checkHeader(ElfFile& elf, const Header& h) {
  if (std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0) {
    elf.fail("is not a shared object (no ELF header)");
  }
  if (h.e_ident[EI_CLASS] != kNativeClass ||
      (kNativeMachine != EM_NONE && h.e_machine != kNativeMachine)) {
    elf.fail("is a shared object for another machine (ELF class " +
             std::to_string(h.e_ident[EI_CLASS]) + ", machine " + std::to_string(h.e_machine) +
             ")");
  }
  if (h.e_type != ET_DYN) {
    elf.fail(h.e_type == ET_EXEC ? "is not a shared object (an executable)"
             : h.e_type == ET_REL
                 ? "is not a shared object (an object file: link it as a MODULE library)"
                 : "is not a shared object (ELF type " + std::to_string(h.e_type) + ")");
  }
  if (h.e_shnum == 0 || h.e_shentsize != sizeof(SectionHeader) || h.e_shstrndx >= h.e_shnum) {
    elf.fail("is not a shared object (no section table)");
  }
}

std::string sectionName(ElfFile& elf, const SectionHeader& names, std::uint32_t offset) {
  if (offset >= names.sh_size) {
    return {};
  }
  const auto length = std::min<std::uint64_t>(names.sh_size - offset, 64);
  std::string name = elf.bytes(names.sh_offset + offset, length);
  return name.substr(0, name.find('\0'));
}

}  // namespace

std::optional<PluginStamp> readPluginStamp(const std::filesystem::path& file) {
  ElfFile elf(file);
  if (elf.size() < SELFMAG || elf.bytes(0, SELFMAG) != std::string(ELFMAG, SELFMAG)) {
    elf.fail("is not a shared object (no ELF header)");
  }
  const auto header = elf.read<Header>(0);
  checkHeader(elf, header);
  const auto sectionAt = [&](std::size_t i) {
    return elf.read<SectionHeader>(header.e_shoff + i * sizeof(SectionHeader));
  };
  const SectionHeader names = sectionAt(header.e_shstrndx);
  for (std::size_t i = 0; i < header.e_shnum; ++i) {
    const SectionHeader s = sectionAt(i);
    if (s.sh_type == SHT_NOBITS || sectionName(elf, names, s.sh_name) != KNOWTEAM_PLUGIN_SECTION) {
      continue;
    }
    std::string text = elf.bytes(s.sh_offset, std::min<std::uint64_t>(s.sh_size, kMaxStamp));
    return PluginStamp::parse(text.substr(0, text.find('\0')));
  }
  return std::nullopt;
}

}  // namespace knowteam::agent
