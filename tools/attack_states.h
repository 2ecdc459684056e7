#pragma once

// augtask-attack's attacks on the run's own traffic (issue 24): it sniffs the plant's
// joint_state_t datagrams on <prefix>state (raw LC02, read with a plain socket) and sends
// byte-patched or verbatim copies back, as a stranger on the link would. No liblcm, no message
// types: the fields it changes sit at fixed offsets of joint_state_t's encoding (below).

#include <netinet/in.h>

#include <string>

namespace augtask_attack {

/// joint_state_t's encoding (lcmtypes/joint_state_t.lcm): an 8-byte fingerprint, then the
/// fields big-endian in order: utime_sim, utime_wall, seq (24), session_id (32), num_joints (40),
/// holding (44), controller_id (45), ...
inline constexpr int kSeqOffset = 24;
inline constexpr int kControllerIdOffset = 45;

struct Report {
  int sent = 0;
  int failed = 0;
  std::string note;  ///< e.g. why nothing was sent
};

/// Forged states copying the newest sniffed one, with seq + 10, + 11, + 12 and another
/// controller id, three at a time, `rate` bursts per second, `count` states in all (the
/// issue's attack: 3 stopped the controller, 40 made 357 seq gaps). `keep_controller`: keep
/// the sniffed controller id (the seq attack alone).
Report ForgeOtherControllerStates(const sockaddr_in& group, const std::string& channel,
                                  int count, double rate, double duration_s, unsigned seed,
                                  bool keep_controller);

/// Waits for the plant to fall silent (no state for 0.1 s after at least one), then sends its
/// last state verbatim (signed or not), `rate` per second, until `count` or `duration_s`.
Report ReplayLastState(const sockaddr_in& group, const std::string& channel, int count,
                       double rate, double duration_s);

}  // namespace augtask_attack
