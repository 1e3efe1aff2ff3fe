#include "viz/png_io.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <stdexcept>
#include <string>

namespace surfsph::viz {

Image read_png(const std::filesystem::path& png) {
  const auto fail = [&](const std::string& why) { return std::runtime_error("cannot read PNG " + png.string() + ": " + why); };
  if (!std::filesystem::is_regular_file(png)) throw fail("no such file");
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(png.c_str())) throw fail("not a PNG file");
  reader->SetFileName(png.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  const int channels = data->GetNumberOfScalarComponents();
  if (reader->GetErrorCode() != 0 || dims[0] <= 0 || dims[1] <= 0) throw fail("decoding failed");
  if (data->GetScalarType() != VTK_UNSIGNED_CHAR || channels < 1 || channels > 4) throw fail("not an 8-bit image");

  Image image;
  image.width = dims[0];
  image.height = dims[1];
  image.rgb.resize(3 * static_cast<std::size_t>(image.width) * image.height);
  const auto* src = static_cast<const unsigned char*>(data->GetScalarPointer());
  for (int row = 0; row < image.height; ++row) {
    // vtkImageData puts the image's bottom row first
    const unsigned char* in = src + static_cast<std::size_t>(image.height - 1 - row) * image.width * channels;
    unsigned char* out = &image.rgb[3 * static_cast<std::size_t>(row) * image.width];
    for (int col = 0; col < image.width; ++col, in += channels, out += 3) {
      const bool grey = channels <= 2;
      out[0] = in[0];
      out[1] = grey ? in[0] : in[1];
      out[2] = grey ? in[0] : in[2];
    }
  }
  return image;
}

}  // namespace surfsph::viz
