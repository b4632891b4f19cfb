// H.264 / yuv420p MP4 encoding through FFmpeg's libraries, on its own thread
// so the renderer does not wait for the encoder. The file is written inside
// a private workspace beside PATH (base/private_workspace.h: FFmpeg follows
// links) and renamed to PATH on Finish, which must be absent or a plain
// file: a failed or abandoned video leaves nothing.
#ifndef HBIRD_RENDER_VIDEO_ENCODER_H_
#define HBIRD_RENDER_VIDEO_ENCODER_H_

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

namespace hbird {

class PrivateWorkspace;

struct VideoFormat {
  int width_px = 640;   // even (4:2:0 chroma)
  int height_px = 480;  // even
  int fps = 30;
  int crf = 23;  // x264 constant rate factor: 0 lossless .. 51 worst
};

class VideoEncoder {
 public:
  // Opens a temporary in a private workspace beside PATH, unique to this
  // encoder (DIR/.hbird-work-XXXXXX/video.mp4), and sets up the encoder.
  // Throws std::runtime_error (one line) if the file cannot be created, the
  // format is invalid, or FFmpeg has no H.264 encoder.
  VideoEncoder(std::string path, const VideoFormat& format);
  // Without Finish: stops the thread and removes the temporary.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Queues one frame of packed RGB, row 0 at the bottom (as mjr_readPixels
  // gives it), width x height x 3 bytes. Blocks only while the queue is full.
  // Throws if encoding has failed.
  void AddFrame(std::span<const std::uint8_t> rgb_bottom_up);

  // Encodes what is queued, writes the trailer and renames the temporary to
  // PATH.
  void Finish();

  int frames_queued() const { return frames_queued_; }
  const std::string& temporary_path() const { return temporary_path_; }

 private:
  struct Codec;  // FFmpeg state, owned by the encoding thread after start

  void EncodeLoop();
  void ThrowIfFailed();

  std::string path_;
  // Before codec_, so FFmpeg has closed its file when the workspace goes.
  std::unique_ptr<PrivateWorkspace> workspace_;
  std::string temporary_path_;
  VideoFormat format_;
  std::unique_ptr<Codec> codec_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::vector<std::uint8_t>> queue_;   // frames to encode
  std::vector<std::vector<std::uint8_t>> spare_;  // buffers to reuse
  bool closing_ = false;
  bool aborted_ = false;  // destructor before Finish: drop queued frames
  std::string error_;     // set by the encoding thread
  int frames_queued_ = 0;
  bool finished_ = false;
  std::thread thread_;
};

}  // namespace hbird

#endif  // HBIRD_RENDER_VIDEO_ENCODER_H_
