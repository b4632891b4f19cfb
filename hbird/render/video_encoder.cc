#include "hbird/render/video_encoder.h"

extern "C" {
#include <libavutil/error.h>
#include <libavutil/opt.h>
}

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "hbird/base/atomic_file.h"
#include "hbird/base/private_workspace.h"
#include "hbird/render/ffmpeg_handles.h"
#include "hbird/render/offscreen_context.h"

namespace hbird {
namespace {

// The file FFmpeg writes inside the encoder's private workspace.
constexpr const char* kTemporaryName = "video.mp4";

std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

// Some x264 builds are lossless-only or absent: take the first H.264 one.
const AVCodec* FindH264Encoder() {
  if (const AVCodec* codec = avcodec_find_encoder_by_name("libx264")) {
    return codec;
  }
  return avcodec_find_encoder(AV_CODEC_ID_H264);
}

// A private workspace in the video's directory; the error names the video.
std::unique_ptr<PrivateWorkspace> WorkspaceBeside(const std::string& path) {
  try {
    return std::make_unique<PrivateWorkspace>(
        std::filesystem::path(path).parent_path().string());
  } catch (const std::exception& error) {
    throw RenderError(fmt::format("cannot write '{}': {}", path, error.what()));
  }
}

}  // namespace

struct VideoEncoder::Codec {
  UniqueAvOutputFormat format;
  UniqueAvCodecContext encoder;
  UniqueAvFrame frame;
  UniqueAvPacket packet;
  UniqueSwsContext to_yuv;
  AVStream* stream = nullptr;  // owned by `format`
  std::int64_t next_pts = 0;

  // Sends `input` (nullptr: flush) and writes every packet that comes out.
  void Encode(const AVFrame* input) {
    int status = avcodec_send_frame(encoder.get(), input);
    if (status < 0) {
      throw RenderError("encoding a frame failed: " + AvError(status));
    }
    while (true) {
      status = avcodec_receive_packet(encoder.get(), packet.get());
      if (status == AVERROR(EAGAIN) || status == AVERROR_EOF) return;
      if (status < 0) {
        throw RenderError("encoding a frame failed: " + AvError(status));
      }
      av_packet_rescale_ts(packet.get(), encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      status = av_interleaved_write_frame(format.get(), packet.get());
      if (status < 0) {
        throw RenderError("writing the video failed: " + AvError(status));
      }
    }
  }
};

VideoEncoder::VideoEncoder(std::string path, const VideoFormat& format)
    : path_(std::move(path)),
      // FFmpeg opens by name and follows links: it writes into a private
      // directory of this encoder's, beside the video.
      workspace_(WorkspaceBeside(path_)),
      temporary_path_(workspace_->PathOf(kTemporaryName)),
      format_(format),
      codec_(std::make_unique<Codec>()) {
  if (format.width_px <= 0 || format.height_px <= 0 ||
      format.width_px % 2 != 0 || format.height_px % 2 != 0) {
    throw RenderError(
        fmt::format("video {}x{}: expected even, positive sizes (4:2:0 chroma)",
                    format.width_px, format.height_px));
  }
  if (format.fps <= 0) {
    throw RenderError(fmt::format("video fps {}: expected > 0", format.fps));
  }
  // FFmpeg's log level is per process; its errors reach the caller as
  // exceptions, so its chatter (x264 statistics, muxer passes) is muted.
  if (av_log_get_level() > AV_LOG_ERROR) av_log_set_level(AV_LOG_ERROR);
  Codec& c = *codec_;
  AVFormatContext* format_context = nullptr;
  // The container is named, not guessed from the temporary's extension.
  int status = avformat_alloc_output_context2(&format_context, nullptr, "mp4",
                                              temporary_path_.c_str());
  if (status < 0 || format_context == nullptr) {
    throw RenderError("FFmpeg has no MP4 muxer: " + AvError(status));
  }
  c.format.reset(format_context);
  const AVCodec* h264 = FindH264Encoder();
  if (h264 == nullptr) {
    throw RenderError("FFmpeg has no H.264 encoder (install libx264)");
  }
  c.stream = avformat_new_stream(c.format.get(), nullptr);
  c.encoder.reset(avcodec_alloc_context3(h264));
  c.frame.reset(av_frame_alloc());
  c.packet.reset(av_packet_alloc());
  if (c.stream == nullptr || !c.encoder || !c.frame || !c.packet) {
    throw RenderError("FFmpeg ran out of memory");
  }
  AVCodecContext& e = *c.encoder;
  e.width = format.width_px;
  e.height = format.height_px;
  e.time_base = AVRational{1, format.fps};
  e.framerate = AVRational{format.fps, 1};
  e.pix_fmt = AV_PIX_FMT_YUV420P;  // what browsers and players decode
  e.gop_size = format.fps;         // a key frame a second, for seeking
  // One thread: the other core renders.
  e.thread_count = 1;
  if (c.format->oformat->flags & AVFMT_GLOBALHEADER) {
    e.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  AVDictionary* options = nullptr;
  // superfast: about half the CPU of veryfast, so encoding keeps up with
  // rendering on a shared 2-core machine; files stay small at this crf.
  av_dict_set(&options, "preset", "superfast", 0);
  av_dict_set(&options, "crf", fmt::format("{}", format.crf).c_str(), 0);
  status = avcodec_open2(&e, h264, &options);
  av_dict_free(&options);  // what the encoder did not take
  if (status < 0) {
    throw RenderError(fmt::format("cannot open the H.264 encoder at {}x{}: {}",
                                  format.width_px, format.height_px,
                                  AvError(status)));
  }
  status = avcodec_parameters_from_context(c.stream->codecpar, &e);
  if (status < 0) {
    throw RenderError("FFmpeg stream set-up failed: " + AvError(status));
  }
  c.stream->time_base = e.time_base;

  status = avio_open(&c.format->pb, temporary_path_.c_str(), AVIO_FLAG_WRITE);
  if (status < 0) {
    throw RenderError(
        fmt::format("cannot write '{}': {}", path_, AvError(status)));
  }
  AVDictionary* muxer_options = nullptr;
  // The index first, so browsers start playing before the whole file loads.
  av_dict_set(&muxer_options, "movflags", "+faststart", 0);
  status = avformat_write_header(c.format.get(), &muxer_options);
  av_dict_free(&muxer_options);
  if (status < 0) {
    c.format.reset();
    std::remove(temporary_path_.c_str());
    throw RenderError(
        fmt::format("cannot write '{}': {}", path_, AvError(status)));
  }

  c.frame->format = e.pix_fmt;
  c.frame->width = e.width;
  c.frame->height = e.height;
  status = av_frame_get_buffer(c.frame.get(), 0);
  c.to_yuv.reset(sws_getContext(e.width, e.height, AV_PIX_FMT_RGB24, e.width,
                                e.height, AV_PIX_FMT_YUV420P, SWS_BILINEAR,
                                nullptr, nullptr, nullptr));
  if (status < 0 || !c.to_yuv) {
    c.format.reset();
    std::remove(temporary_path_.c_str());
    throw RenderError("FFmpeg frame set-up failed");
  }
  thread_ = std::thread([this] { EncodeLoop(); });
}

VideoEncoder::~VideoEncoder() {
  if (thread_.joinable()) {
    {
      std::lock_guard lock(mutex_);
      closing_ = true;
      aborted_ = true;
      queue_.clear();
    }
    changed_.notify_all();
    thread_.join();
  }
  if (!finished_) {
    codec_.reset();  // closes the file
    std::remove(temporary_path_.c_str());
  }
}

void VideoEncoder::ThrowIfFailed() {
  if (!error_.empty()) throw RenderError(error_);
}

void VideoEncoder::AddFrame(std::span<const std::uint8_t> rgb_bottom_up) {
  const std::size_t bytes =
      static_cast<std::size_t>(format_.width_px) * format_.height_px * 3;
  if (rgb_bottom_up.size() != bytes) {
    throw RenderError(fmt::format("video frame has {} bytes, expected {}",
                                  rgb_bottom_up.size(), bytes));
  }
  std::vector<std::uint8_t> buffer;
  {
    std::unique_lock lock(mutex_);
    // A few frames in flight keep both threads busy without unbounded memory.
    constexpr std::size_t kMaxQueued = 4;
    changed_.wait(
        lock, [&] { return queue_.size() < kMaxQueued || !error_.empty(); });
    ThrowIfFailed();
    if (closing_) throw std::logic_error("VideoEncoder: frame after Finish");
    if (!spare_.empty()) {
      buffer = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  buffer.assign(rgb_bottom_up.begin(), rgb_bottom_up.end());
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(buffer));
    ++frames_queued_;
  }
  changed_.notify_all();
}

void VideoEncoder::EncodeLoop() {
  Codec& c = *codec_;
  const int width = format_.width_px;
  const int height = format_.height_px;
  try {
    while (true) {
      std::vector<std::uint8_t> rgb;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
        if (aborted_) return;
        if (queue_.empty()) break;  // closing, all encoded
        rgb = std::move(queue_.front());
        queue_.pop_front();
      }
      changed_.notify_all();
      int status = av_frame_make_writable(c.frame.get());
      if (status < 0) {
        throw RenderError("FFmpeg frame not writable: " + AvError(status));
      }
      // The last row first with a negative stride flips GL's bottom-up rows.
      const std::uint8_t* source[1] = {
          rgb.data() + static_cast<std::size_t>(height - 1) * width * 3};
      const int source_stride[1] = {-3 * width};
      sws_scale(c.to_yuv.get(), source, source_stride, 0, height, c.frame->data,
                c.frame->linesize);
      c.frame->pts = c.next_pts++;
      c.Encode(c.frame.get());
      {
        std::lock_guard lock(mutex_);
        spare_.push_back(std::move(rgb));
      }
    }
    c.Encode(nullptr);  // flush the frames the encoder holds back
    const int status = av_write_trailer(c.format.get());
    if (status < 0) {
      throw RenderError(
          fmt::format("cannot write '{}': {}", path_, AvError(status)));
    }
  } catch (const std::exception& error) {
    std::lock_guard lock(mutex_);
    error_ = error.what();
    queue_.clear();
  }
  changed_.notify_all();
}

void VideoEncoder::Finish() {
  if (finished_) return;
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  ThrowIfFailed();  // the destructor removes the temporary
  if (avio_closep(&codec_->format->pb) < 0) {
    throw RenderError(fmt::format("cannot write '{}'", path_));
  }
  workspace_->Install(kTemporaryName, path_);
  workspace_.reset();  // nothing left in it
  finished_ = true;
}

}  // namespace hbird
