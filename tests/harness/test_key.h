#pragma once
/// @file
/// The command key of process tests: the host key (command_authority.h), the
/// one every process and `femservo launch` use when no key is named — so a
/// test signs as an operator on this host would.

#include "procs/runtime/command_key.h"
#include "procs/runtime/message_auth.h"

namespace femservo::testing {

/// The host key, created on first use.
const CommandKey& HostKey();

/// `msg` signed with the host key.
template <class Msg>
Msg SignedWithHostKey(Msg msg) {
  SignMessage(HostKey(), &msg);
  return msg;
}

}  // namespace femservo::testing
