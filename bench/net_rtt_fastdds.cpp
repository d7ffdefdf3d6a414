// The Fast DDS peer of bench/net_rtt: DDS over UDPv4 on 127.0.0.1 or over shared memory (each
// alone, built-in transports off), RELIABLE, KEEP_LAST 1. The type is written by hand with
// Fast CDR (no IDL generator): a uint32 id and a sequence<int32>.
//   net_rtt_fastdds ping|echo udp|shm [--count N] [--rate HZ] [--max-exp E]
#include <cmath>
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include "net_rtt_common.hpp"

namespace fdds = eprosima::fastdds::dds;

namespace {

struct PingData {
  std::uint32_t id = 0;
  std::vector<std::int32_t> payload;
};

class PingType : public fdds::TopicDataType {
 public:
  PingType() {
    setName("knowteam::bench::Ping");
    m_typeSize = 4 + 4 + 4 + 4 * (1u << 20) + 8;  // encapsulation, id, length, the largest payload
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    auto* d = static_cast<PingData*>(data);
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->max_size);
    eprosima::fastcdr::Cdr ser(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    payload->encapsulation =
        ser.endianness() == eprosima::fastcdr::Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
    ser.serialize_encapsulation();
    ser << d->id << d->payload;
    payload->length = static_cast<std::uint32_t>(ser.getSerializedDataLength());
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    auto* d = static_cast<PingData*>(data);
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->length);
    eprosima::fastcdr::Cdr deser(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                                 eprosima::fastcdr::Cdr::DDS_CDR);
    try {
      deser.read_encapsulation();
      deser >> d->id >> d->payload;
    } catch (...) {
      return false;
    }
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] {
      return static_cast<std::uint32_t>(4 + 4 + 4 +
                                        4 * static_cast<PingData*>(data)->payload.size() + 8);
    };
  }
  void* createData() override { return new PingData(); }
  void deleteData(void* data) override { delete static_cast<PingData*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: net_rtt_fastdds ping|echo udp|shm [options]\n");
    return 2;
  }
  knowteam::bench::rtt::pinFromEnvironment();
  const std::string role = argv[1];
  const std::string transport = argv[2];
  fdds::DomainParticipantQos pqos;
  pqos.transport().use_builtin_transports = false;
  if (transport == "shm") {
    auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    shm->segment_size(32u << 20);
    shm->max_message_size(8u << 20);
    pqos.transport().user_transports.push_back(shm);
  } else {
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.push_back("127.0.0.1");
    udp->sendBufferSize = 8u << 20;
    udp->receiveBufferSize = 8u << 20;
    pqos.transport().user_transports.push_back(udp);
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* participant = factory->create_participant(42, pqos);
  if (participant == nullptr) {
    std::fprintf(stderr, "net_rtt_fastdds: cannot create the participant\n");
    return 1;
  }
  fdds::TypeSupport type(new PingType());
  type.register_type(participant);
  fdds::Topic* pingTopic =
      participant->create_topic("rtt_ping", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Topic* pongTopic =
      participant->create_topic("rtt_pong", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher* publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::Subscriber* subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  fdds::DataWriterQos wqos = fdds::DATAWRITER_QOS_DEFAULT;
  wqos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  wqos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  wqos.history().depth = 1;
  wqos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  fdds::DataReaderQos rqos = fdds::DATAREADER_QOS_DEFAULT;
  rqos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  rqos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  rqos.history().depth = 1;
  rqos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  const bool ping = role == "ping";
  fdds::DataWriter* writer = publisher->create_datawriter(ping ? pingTopic : pongTopic, wqos);
  fdds::DataReader* reader = subscriber->create_datareader(ping ? pongTopic : pingTopic, rqos);
  if (writer == nullptr || reader == nullptr) {
    std::fprintf(stderr, "net_rtt_fastdds: cannot create the writer or reader\n");
    return 1;
  }
  PingData in;
  fdds::SampleInfo info;
  if (!ping) {
    while (true) {
      if (reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(1, 0))) {
        while (reader->take_next_sample(&in, &info) == ReturnCode_t::RETCODE_OK) {
          if (info.valid_data)
            writer->write(&in);
        }
      }
    }
  }
  const auto options = knowteam::bench::rtt::parsePingOptions(argc, argv, 3);
  PingData out;
  int rc = knowteam::bench::rtt::runPing(
      options,
      [&](std::uint32_t id, std::size_t ints) {
        out.id = id;
        out.payload.resize(ints);
        for (std::size_t i = 0; i < ints; ++i)
          out.payload[i] = static_cast<std::int32_t>(i);
        writer->write(&out);
      },
      [&](std::uint32_t id, std::chrono::milliseconds timeout) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (true) {
          const auto left =
              std::chrono::duration<double>(deadline - std::chrono::steady_clock::now());
          if (left.count() < 0)
            return false;
          const auto ns =
              static_cast<std::uint32_t>((left.count() - std::floor(left.count())) * 1e9);
          if (reader->wait_for_unread_message(
                  eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(left.count()), ns))) {
            while (reader->take_next_sample(&in, &info) == ReturnCode_t::RETCODE_OK) {
              if (info.valid_data && in.id == id)
                return true;
            }
          }
        }
      });
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return rc;
}
