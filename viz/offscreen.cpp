#include "viz/offscreen.hpp"

#include <stdexcept>
#include <system_error>

#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkWindowToImageFilter.h>

namespace surfsph::viz {

void set_up_offscreen(vtkRenderWindow* window, int width, int height, const DisplayConnection& display) {
  window->SetDisplayId(display.get());  // not owned: VTK leaves it open
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
}

void write_window_png(vtkRenderWindow* window, const std::filesystem::path& png) {
  const std::filesystem::path folder = png.has_parent_path() ? png.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(folder)) throw std::runtime_error("cannot write " + png.string() + " (no folder " + folder.string() + ")");
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->SetInputBufferTypeToRGB();
  grab->Update();
  const std::filesystem::path tmp = png.string() + ".tmp";
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(tmp.c_str());
  writer->Write();
  std::error_code ec;
  if (writer->GetErrorCode() != vtkErrorCode::NoError || !std::filesystem::is_regular_file(tmp, ec)) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + png.string() + " (" + vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode()) + ")");
  }
  std::filesystem::rename(tmp, png, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + png.string() + " (" + ec.message() + ")");
  }
}

}  // namespace surfsph::viz
