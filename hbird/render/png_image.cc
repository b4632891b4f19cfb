#include "hbird/render/png_image.h"

#include <fmt/format.h>

#include <cstring>
#include <stdexcept>
#include <string_view>

#include "hbird/base/atomic_file.h"
#include "hbird/render/ffmpeg_handles.h"
#include "hbird/render/offscreen_context.h"

namespace hbird {

void WritePng(const std::string& path, int width_px, int height_px,
              std::span<const std::uint8_t> rgb_bottom_up) {
  const std::size_t row_bytes = static_cast<std::size_t>(width_px) * 3;
  if (width_px <= 0 || height_px <= 0 ||
      rgb_bottom_up.size() != row_bytes * height_px) {
    throw std::invalid_argument(fmt::format("PNG {}x{}: got {} bytes of RGB",
                                            width_px, height_px,
                                            rgb_bottom_up.size()));
  }
  const AVCodec* png = avcodec_find_encoder(AV_CODEC_ID_PNG);
  if (png == nullptr) throw RenderError("FFmpeg has no PNG encoder");
  const UniqueAvCodecContext encoder(avcodec_alloc_context3(png));
  const UniqueAvFrame frame(av_frame_alloc());
  const UniqueAvPacket packet(av_packet_alloc());
  if (!encoder || !frame || !packet) {
    throw RenderError("FFmpeg ran out of memory");
  }
  encoder->width = width_px;
  encoder->height = height_px;
  encoder->pix_fmt = AV_PIX_FMT_RGB24;
  encoder->time_base = AVRational{1, 1};
  encoder->compression_level = 9;  // small files for documents
  if (avcodec_open2(encoder.get(), png, nullptr) < 0) {
    throw RenderError("cannot open FFmpeg's PNG encoder");
  }
  frame->format = AV_PIX_FMT_RGB24;
  frame->width = width_px;
  frame->height = height_px;
  if (av_frame_get_buffer(frame.get(), 0) < 0) {
    throw RenderError("FFmpeg ran out of memory");
  }
  for (int row = 0; row < height_px; ++row) {  // GL rows are bottom-up
    std::memcpy(
        frame->data[0] + static_cast<std::size_t>(row) * frame->linesize[0],
        rgb_bottom_up.data() + (height_px - 1 - row) * row_bytes, row_bytes);
  }
  if (avcodec_send_frame(encoder.get(), frame.get()) < 0 ||
      avcodec_receive_packet(encoder.get(), packet.get()) < 0) {
    throw RenderError("PNG encoding failed");
  }
  WriteFileAtomically(
      path, std::string_view(reinterpret_cast<const char*>(packet->data),
                             packet->size));
}

}  // namespace hbird
