#include <gtest/gtest.h>

#include "knowteam/core/Error.hpp"
#include "knowteam/net/Address.hpp"

namespace knowteam::net {
namespace {

std::string errorOf(const std::string& text) {
  try {
    Address::parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Address, AcceptsEveryTransport) {
  EXPECT_EQ(Address::parse("ipc:///tmp/x").transport(), Transport::Ipc);
  EXPECT_EQ(Address::parse("ipc://@abstract").transport(), Transport::Ipc);
  EXPECT_EQ(Address::parse("tcp://127.0.0.1:5555").transport(), Transport::Tcp);
  EXPECT_EQ(Address::parse("tcp://*:*").transport(), Transport::Tcp);
  EXPECT_EQ(Address::parse("tcp://[::1]:5555").transport(), Transport::Tcp);
  EXPECT_EQ(Address::parse("epgm://eth0;239.192.1.1:5555").transport(), Transport::Epgm);
  EXPECT_EQ(Address::parse("pgm://eth0;239.192.1.1:5555").transport(), Transport::Pgm);
  EXPECT_EQ(Address::parse("norm://2,lo;239.192.1.1:5555").transport(), Transport::Norm);
  EXPECT_EQ(Address::parse("norm://239.192.1.1:5555").transport(), Transport::Norm);
  EXPECT_EQ(Address::parse("inproc://team").transport(), Transport::Inproc);
  EXPECT_TRUE(Address::parse("epgm://eth0;239.192.1.1:5555").isMulticast());
  EXPECT_FALSE(Address::parse("tcp://a:1").isMulticast());
}

TEST(Address, SaysWhatIsWrongWithWhichAddress) {
  EXPECT_NE(errorOf("udp://1.2.3.4:5").find("unknown transport 'udp'"), std::string::npos);
  EXPECT_NE(errorOf("udp://1.2.3.4:5").find("[udp://1.2.3.4:5]"), std::string::npos);
  EXPECT_NE(errorOf("127.0.0.1:5555").find("expected <transport>://"), std::string::npos);
  EXPECT_NE(errorOf("tcp://").find("nothing after"), std::string::npos);
  EXPECT_NE(errorOf("tcp://localhost").find("<host>:<port>"), std::string::npos);
  EXPECT_NE(errorOf("tcp://:5555").find("no host"), std::string::npos);
  EXPECT_NE(errorOf("tcp://a:0").find("1 to 65535"), std::string::npos);
  EXPECT_NE(errorOf("tcp://a:65536").find("1 to 65535"), std::string::npos);
  EXPECT_NE(errorOf("tcp://a:12x").find("'12x'"), std::string::npos);
  EXPECT_NE(errorOf("ipc:///" + std::string(120, 'p')).find("at most 107 fit"), std::string::npos);
  EXPECT_NE(errorOf("epgm://239.192.1.1:5555").find("<interface>;"), std::string::npos);
  EXPECT_NE(errorOf("epgm://eth0;10.0.0.1:5555").find("not a multicast group"), std::string::npos);
  EXPECT_NE(errorOf("epgm://eth0;nohost:5555").find("not an IPv4 address"), std::string::npos);
  EXPECT_NE(errorOf("epgm://eth0;239.1.1.1:*").find("1 to 65535"), std::string::npos);
  EXPECT_NE(errorOf("norm://lo;1.2.3.4:5").find("not a multicast group"), std::string::npos);
}

}  // namespace
}  // namespace knowteam::net
