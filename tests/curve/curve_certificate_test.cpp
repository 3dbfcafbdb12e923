// CurveZMQ certificates: written in ZeroMQ's format, read back, refused when damaged, and the keys they hold
// carry a real CURVE handshake between two libzmq sockets (and keep a client with the wrong server key out).

#include "curve/curve_certificate.h"

#include <gtest/gtest.h>
#include <zmq.h>

#include <filesystem>
#include <fstream>

#include "support/process.h"
#include "support/test_data.h"

namespace swoop {
namespace {

namespace fs = std::filesystem;

void set(void* socket, int option, const std::string& value) {
  ASSERT_EQ(zmq_setsockopt(socket, option, value.data(), value.size()), 0) << zmq_strerror(zmq_errno());
}

// A REQ/REP round trip over loopback with the server's secret certificate and the client's pair; true when the
// reply came back within a second.
bool curve_round_trip(const CurveKeys& server, const std::string& server_public_seen_by_client,
                      const CurveKeys& client) {
  void* context = zmq_ctx_new();
  void* rep = zmq_socket(context, ZMQ_REP);
  void* req = zmq_socket(context, ZMQ_REQ);
  const int one = 1, linger = 0, timeout_ms = 1000;
  zmq_setsockopt(rep, ZMQ_CURVE_SERVER, &one, sizeof one);
  set(rep, ZMQ_CURVE_SECRETKEY, server.secret_key);
  set(req, ZMQ_CURVE_SERVERKEY, server_public_seen_by_client);
  set(req, ZMQ_CURVE_PUBLICKEY, client.public_key);
  set(req, ZMQ_CURVE_SECRETKEY, client.secret_key);
  for (void* s : {rep, req}) {
    zmq_setsockopt(s, ZMQ_LINGER, &linger, sizeof linger);
    zmq_setsockopt(s, ZMQ_RCVTIMEO, &timeout_ms, sizeof timeout_ms);
  }
  zmq_bind(rep, "tcp://127.0.0.1:*");
  char endpoint[256];
  std::size_t size = sizeof endpoint;
  zmq_getsockopt(rep, ZMQ_LAST_ENDPOINT, endpoint, &size);
  zmq_connect(req, endpoint);
  zmq_send(req, "pose", 4, 0);
  char buffer[16];
  bool answered = false;
  if (zmq_recv(rep, buffer, sizeof buffer, 0) == 4) {
    zmq_send(rep, "target", 6, 0);
    answered = zmq_recv(req, buffer, sizeof buffer, 0) == 6;
  }
  zmq_close(req);
  zmq_close(rep);
  zmq_ctx_term(context);
  return answered;
}

TEST(CurveCertificate, WrittenInZeroMqsFormatAndReadBack) {
  const fs::path dir = test::temp_dir("curve");
  const CurveKeys keys = generate_curve_keys();
  const auto [public_path, secret_path] = write_curve_certificates(dir.string(), "camera", keys);
  EXPECT_EQ(public_path, (dir / "camera.key").string());
  EXPECT_EQ(secret_path, (dir / "camera.key_secret").string());
  const CurveKeys seen = read_curve_certificate(public_path);
  EXPECT_EQ(seen.public_key, keys.public_key);
  EXPECT_TRUE(seen.secret_key.empty());  // a public certificate gives nothing else away
  const CurveKeys own = read_curve_certificate(secret_path);
  EXPECT_EQ(own.public_key, keys.public_key);
  EXPECT_EQ(own.secret_key, keys.secret_key);
  EXPECT_EQ(fs::status(secret_path).permissions() & (fs::perms::group_all | fs::perms::others_all), fs::perms::none);
  const std::string text = test::read_text(public_path);
  EXPECT_NE(text.find("metadata\ncurve\n    public-key = \"" + keys.public_key + "\"\n"), std::string::npos) << text;
}

TEST(CurveCertificate, TheKeysCarryACurveHandshakeAndTheWrongServerKeyIsKeptOut) {
  const fs::path dir = test::temp_dir("curve_handshake");
  write_curve_certificates(dir.string(), "vision", generate_curve_keys());
  write_curve_certificates(dir.string(), "camera", generate_curve_keys());
  const CurveKeys server = read_curve_certificate((dir / "vision.key_secret").string());
  const CurveKeys client = read_curve_certificate((dir / "camera.key_secret").string());
  const std::string server_public = read_curve_certificate((dir / "vision.key").string()).public_key;
  EXPECT_TRUE(curve_round_trip(server, server_public, client));
  EXPECT_FALSE(curve_round_trip(server, generate_curve_keys().public_key, client));
}

TEST(CurveCertificate, MissingOrDamagedCertificatesAreNamedErrors) {
  const fs::path dir = test::temp_dir("curve_bad");
  EXPECT_EQ(test::error_code_of([&] { read_curve_certificate((dir / "none.key").string()); }),
            ErrorCode::file_not_found);
  std::ofstream(dir / "short.key") << "metadata\ncurve\n    public-key = \"tooshort\"\n";
  EXPECT_EQ(test::error_code_of([&] { read_curve_certificate((dir / "short.key").string()); }),
            ErrorCode::corrupt_payload);
  const CurveKeys keys = generate_curve_keys();
  std::ofstream(dir / "bad_secret.key_secret")
      << "curve\n    public-key = \"" << keys.public_key << "\"\n    secret-key = \"" << std::string(40, '~') << "\"\n";
  EXPECT_EQ(test::error_code_of([&] { read_curve_certificate((dir / "bad_secret.key_secret").string()); }),
            ErrorCode::corrupt_payload);
}

}  // namespace
}  // namespace swoop
