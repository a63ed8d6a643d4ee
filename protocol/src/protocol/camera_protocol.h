// Numbers and names of the network camera protocol (protocol/CAMERA.md), shared by the camera
// server of the simulator and the client in scanhost. Host-only, but kept C++14 without standard
// headers like the rest of protocol/, so a small embedded camera could compile it too.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace proto {
namespace camera {

constexpr int kVersion = 1;                        // the "v" field of every message
constexpr uint16_t kDefaultPort = 47800;           // TCP port when none is configured
constexpr const char* kDefaultBind = "127.0.0.1";  // servers bind to loopback unless told

constexpr size_t kMaxRequestBytes = 4096;   // one request line, newline included
constexpr size_t kMaxHeaderBytes = 262144;  // one reply header line (metadata may carry a mask)
constexpr size_t kImageBytesCeiling = 64u << 20;     // no image may ever be larger (64 MiB)
constexpr size_t kDefaultMaxImageBytes = 32u << 20;  // what either end accepts by default

constexpr uint32_t kConnectTimeoutMs = 3000;   // client: TCP connect
constexpr uint32_t kCaptureTimeoutMs = 15000;  // client: one request, connect to last image byte
constexpr uint32_t kTransferTimeoutMs = 5000;  // client: longest pause inside the image bytes
constexpr uint32_t kRequestTimeoutMs = 5000;   // server: first to last byte of a request line
constexpr uint32_t kIdleTimeoutMs = 60000;     // server: a connection with no request is closed

// Request operations.
constexpr const char* kOpInfo = "info";
constexpr const char* kOpCapture = "capture";

// Error codes of a reply with "ok": false.
constexpr const char* kErrBadRequest = "bad_request";  // not JSON, missing field, bad type
constexpr const char* kErrUnsupportedVersion = "unsupported_version";
constexpr const char* kErrUnknownOp = "unknown_op";
constexpr const char* kErrBadToken = "bad_token";            // token missing or wrong
constexpr const char* kErrBusy = "busy";                     // another capture is in progress
constexpr const char* kErrCaptureFailed = "capture_failed";  // the camera could not take it
constexpr const char* kErrTooLarge = "too_large";            // image above the client's max_bytes

}  // namespace camera
}  // namespace proto
