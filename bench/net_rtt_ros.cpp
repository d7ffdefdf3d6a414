// The ROS 1 peer of bench/net_rtt: roscpp over TCPROS or UDPROS, rosmaster on 127.0.0.1 (the
// orchestrator starts it). Message: std_msgs/Int32MultiArray, the id in layout.data_offset.
//   net_rtt_ros ping|echo tcp|udp [--count N] [--rate HZ] [--max-exp E]
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/Int32MultiArray.h>

#include "net_rtt_common.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: net_rtt_ros ping|echo tcp|udp [options]\n");
    return 2;
  }
  knowteam::bench::rtt::pinFromEnvironment();
  const std::string role = argv[1];
  const std::string transport = argv[2];
  int rosArgc = 1;
  ros::init(rosArgc, argv, "net_rtt_" + role,
            ros::init_options::NoSigintHandler | ros::init_options::NoRosout);
  ros::NodeHandle node;
  ros::CallbackQueue queue;
  node.setCallbackQueue(&queue);
  const ros::TransportHints hints =
      transport == "udp" ? ros::TransportHints().udp() : ros::TransportHints().tcp().tcpNoDelay();
  using Msg = std_msgs::Int32MultiArray;
  if (role == "echo") {
    ros::Publisher pub = node.advertise<Msg>("rtt_pong", 1000);
    ros::Subscriber sub = node.subscribe<Msg>(
        "rtt_ping", 1000, [&](const Msg::ConstPtr& in) { pub.publish(*in); }, ros::VoidConstPtr(),
        hints);
    while (ros::ok()) {
      queue.callAvailable(ros::WallDuration(1.0));
    }
    return 0;
  }
  ros::Publisher pub = node.advertise<Msg>("rtt_ping", 1000);
  std::uint32_t last = ~0u;
  ros::Subscriber sub = node.subscribe<Msg>(
      "rtt_pong", 1000, [&](const Msg::ConstPtr& in) { last = in->layout.data_offset; },
      ros::VoidConstPtr(), hints);
  const auto options = knowteam::bench::rtt::parsePingOptions(argc, argv, 3);
  Msg message;
  return knowteam::bench::rtt::runPing(
      options,
      [&](std::uint32_t id, std::size_t ints) {
        message.layout.data_offset = id;
        message.data.resize(ints);
        for (std::size_t i = 0; i < ints; ++i)
          message.data[i] = static_cast<std::int32_t>(i);
        pub.publish(message);
      },
      [&](std::uint32_t id, std::chrono::milliseconds timeout) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (last != id) {
          const auto left =
              std::chrono::duration<double>(deadline - std::chrono::steady_clock::now());
          if (left.count() < 0)
            return false;
          queue.callAvailable(ros::WallDuration(left.count()));
        }
        return true;
      });
}
