#pragma once

#include <filesystem>

#include "knowteam/dialogue/Identity.hpp"

namespace knowteam::dialogue {

// An identity on disk (docs/formats/speech-acts.md), mode 0600:
//   name = alice
//   id = 12345678901234567890
//   public = <Z85>
//   secret = <Z85>
// Throws SystemError when it cannot be written; the file is replaced atomically.
void saveIdentity(const std::filesystem::path& file, const Identity& identity);
// Throws InputError naming the file and line for a missing or malformed file.
Identity loadIdentity(const std::filesystem::path& file);

// The public part of an identity, for the peers that talk to it: name, id and public key (a
// secret line, if present, is ignored). Throws InputError naming the file and line.
Peer loadPeer(const std::filesystem::path& file, PeerRole role);
// Writes name, id and public key only.
void savePublicPart(const std::filesystem::path& file, const Identity& identity);

// $KNOWTEAM_IDENTITY_DIR, else $XDG_CONFIG_HOME/knowteam/identities, else
// ~/.config/knowteam/identities.
std::filesystem::path defaultIdentityDirectory();

}  // namespace knowteam::dialogue
