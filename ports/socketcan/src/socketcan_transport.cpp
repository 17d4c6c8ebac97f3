// Opening a CAN_RAW socket, with each way it can fail told in one line.
#include "quadgrasp/socketcan/socketcan_transport.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <net/if_arp.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include "quadgrasp/canopen/cob_id.hpp"

namespace quadgrasp::socketcan {
namespace {

constexpr canid_t kExactStandardId = CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG;

}  // namespace

int receive_filters(std::uint8_t node, CanRole role, struct can_filter* filters) {
  using namespace canopen;
  if (role == CanRole::Master) {
    filters[0] = {sdo_response_cob_id(node), kExactStandardId};
    filters[1] = {emcy_cob_id(node), kExactStandardId};
    filters[2] = {heartbeat_cob_id(node), kExactStandardId};
    filters[3] = {tpdo_cob_id(node), kExactStandardId};  // statusword + position while idle
    return 4;
  }
  if (role == CanRole::Device) {
    filters[0] = {kNmtCobId, kExactStandardId};
    filters[1] = {sdo_request_cob_id(node), kExactStandardId};
    filters[2] = {kHeartbeatBase, 0x780 | CAN_EFF_FLAG | CAN_RTR_FLAG};  // every node's heartbeat
    return 3;
  }
  return 0;
}

namespace {

bool explain(char* error, std::uint32_t size, const char* iface, const char* what, int err) {
  std::snprintf(error, size, "cannot open CAN interface '%s': %s (%s)", iface, what, std::strerror(err));
  return false;
}

}  // namespace

bool open_socketcan(const char* iface, std::uint8_t node, CanRole role, FdCanTransport& transport, char* error,
                    std::uint32_t error_size) {
  if (iface == nullptr || iface[0] == '\0' || std::strlen(iface) >= IFNAMSIZ) {
    std::snprintf(error, error_size, "CAN interface name '%s' must be 1 to %d characters", iface ? iface : "",
                  IFNAMSIZ - 1);
    return false;
  }
  if (!canopen::valid_node_id(node)) {
    std::snprintf(error, error_size, "CAN node id %u is outside 1..127", node);
    return false;
  }
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int err = errno;
    if (err == EAFNOSUPPORT)
      return explain(error, error_size, iface, "this kernel has no CAN support (load the can and can_raw modules)", err);
    if (err == EPROTONOSUPPORT)
      return explain(error, error_size, iface, "the kernel lacks raw CAN sockets (load the can_raw module)", err);
    if (err == EACCES || err == EPERM) return explain(error, error_size, iface, "permission denied", err);
    return explain(error, error_size, iface, "socket(PF_CAN) failed", err);
  }
  FdCanTransport guard(fd);  // closes fd on every early return below

  ifreq request{};
  std::strncpy(request.ifr_name, iface, IFNAMSIZ - 1);
  if (::ioctl(fd, SIOCGIFINDEX, &request) < 0) {
    return explain(error, error_size, iface, "no such network interface (see `ip link`)", errno);
  }
  const int index = request.ifr_ifindex;
  if (::ioctl(fd, SIOCGIFHWADDR, &request) == 0 && request.ifr_hwaddr.sa_family != ARPHRD_CAN) {
    return explain(error, error_size, iface, "not a CAN interface", ENODEV);
  }
  if (::ioctl(fd, SIOCGIFFLAGS, &request) == 0 && !(request.ifr_flags & IFF_UP)) {
    std::snprintf(error, error_size, "CAN interface '%s' is down (ip link set up %s)", iface, iface);
    return false;
  }

  struct can_filter filters[4];
  const int count = receive_filters(node, role, filters);
  if (count > 0 && ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters, count * sizeof filters[0]) < 0) {
    return explain(error, error_size, iface, "setting receive filters failed", errno);
  }
  const can_err_mask_t errors = CAN_ERR_TX_TIMEOUT | CAN_ERR_CRTL | CAN_ERR_ACK | CAN_ERR_BUSOFF |
                                CAN_ERR_BUSERROR | CAN_ERR_PROT | CAN_ERR_RESTARTED;
  if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors) < 0) {
    return explain(error, error_size, iface, "enabling error frames failed", errno);
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = index;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) < 0) {
    const int err = errno;
    if (err == EACCES || err == EPERM) return explain(error, error_size, iface, "permission denied", err);
    return explain(error, error_size, iface, "bind failed", err);
  }
  transport.reset(guard.release());
  return true;
}

}  // namespace quadgrasp::socketcan
