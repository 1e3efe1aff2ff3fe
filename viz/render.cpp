#include "viz/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkContourFilter.h>
#include <vtkCoordinate.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "viz/display.hpp"
#include "viz/offscreen.hpp"

namespace surfsph::viz {

using RGB = std::array<unsigned char, 3>;

namespace {

// Control points of the maps, evenly spaced in t (viridis: matplotlib's, sampled; cool-warm:
// Moreland 2009).
const std::vector<RGB> viridis_pts{{68, 1, 84},    {72, 40, 120},  {62, 74, 137},  {49, 104, 142}, {38, 130, 142},
                                   {31, 158, 137}, {53, 183, 121}, {109, 205, 89}, {180, 222, 44}, {253, 231, 37}};
const std::vector<RGB> cool_warm_pts{{59, 76, 192},   {98, 130, 234},  {141, 176, 254}, {184, 208, 249}, {221, 221, 221},
                                     {245, 196, 173}, {244, 154, 123}, {222, 96, 77},   {180, 4, 38}};

constexpr RGB background{255, 255, 255}, wall_grey{150, 150, 150}, bed_grey{60, 60, 60};

std::string units_of(vtkFieldData* fd, const std::string& field) {
  if (!fd) return "";
  auto* units = vtkStringArray::SafeDownCast(fd->GetAbstractArray("units"));
  if (!units) return "";
  for (vtkIdType i = 0; i < units->GetNumberOfValues(); ++i) {
    const std::string u = units->GetValue(i);
    if (u.rfind(field + "=", 0) == 0) return u.substr(field.size() + 1);
  }
  return "";
}

double time_of(vtkFieldData* fd) {
  vtkDataArray* t = fd ? fd->GetArray("TimeValue") : nullptr;
  return t && t->GetNumberOfTuples() > 0 ? t->GetTuple1(0) : 0.0;
}

// The value of `field` at every point (a vector array by its magnitude; "speed" from
// "velocity").
std::vector<double> point_values(vtkDataSet* d, const std::string& field, const std::string& what) {
  const std::string name = field == "speed" && !d->GetPointData()->GetArray("speed") ? "velocity" : field;
  vtkDataArray* a = d->GetPointData()->GetArray(name.c_str());
  if (!a) {
    std::string known;
    for (int i = 0; i < d->GetPointData()->GetNumberOfArrays(); ++i)
      known += std::string(known.empty() ? "" : ", ") + d->GetPointData()->GetArrayName(i);
    throw std::invalid_argument(what + " has no field '" + field + "' (it has: " + known + (name == "velocity" ? "; speed needs velocity" : "") + ")");
  }
  std::vector<double> v(a->GetNumberOfTuples());
  const int nc = a->GetNumberOfComponents();
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i) {
    if (nc == 1) { v[i] = a->GetComponent(i, 0); continue; }
    double s = 0;
    for (int c = 0; c < nc; ++c) s += a->GetComponent(i, c) * a->GetComponent(i, c);
    v[i] = std::sqrt(s);
  }
  return v;
}

// Colour range and map from the data (finite values where `use` holds) or the user.
void choose_range(ImageLayout& L, const std::vector<double>& v, const std::vector<char>& use, const ImageOptions& opt) {
  std::vector<double> finite;
  double mn = INFINITY, mx = -INFINITY;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (use[i] && std::isfinite(v[i])) { finite.push_back(std::abs(v[i])); mn = std::min(mn, v[i]); mx = std::max(mx, v[i]); }
  const bool sign = is_signed_field(L.field, mn, mx);
  L.map = sign ? ColourMap::cool_warm : ColourMap::viridis;
  if (opt.range) {
    L.range_min = (*opt.range)[0];
    L.range_max = (*opt.range)[1];
  } else if (finite.empty()) {
    L.range_min = 0; L.range_max = 1;
  } else {
    const std::size_t k = std::min(finite.size() - 1, static_cast<std::size_t>(0.995 * finite.size()));
    std::nth_element(finite.begin(), finite.begin() + k, finite.end());
    double top = finite[k] > 0 ? finite[k] : 1.0;
    if (sign) { L.range_min = -top; L.range_max = top; }
    else { L.range_min = mn >= 0 ? 0.0 : mn; L.range_max = std::max(top, L.range_min + 1e-12); }
  }
  if (!(L.range_max > L.range_min)) throw std::invalid_argument("colour range must have max > min");
}

RGB colour_of(const ImageLayout& L, double v) { return colour_at(L.map, (v - L.range_min) / (L.range_max - L.range_min)); }

// Places the world box in the image: equal scales in x and z, a title band on top and the
// colour bar on the right.
void lay_out(ImageLayout& L, int width, int height) {
  L.width = width;
  L.height = height;
  const int left = 40, right = width - 190, top = 70, bottom = height - 40;
  if (right - left < 50 || bottom - top < 50) throw std::invalid_argument("image too small (at least 300 x 200 pixels)");
  const double scale = std::min((right - left) / (L.x1 - L.x0), (bottom - top) / (L.z1 - L.z0));
  const int w = static_cast<int>(std::floor((L.x1 - L.x0) * scale)), h = static_cast<int>(std::floor((L.z1 - L.z0) * scale));
  L.px0 = left + (right - left - w) / 2;
  L.px1 = L.px0 + w;
  L.py0 = top + (bottom - top - h) / 2;
  L.py1 = L.py0 + h;
  L.bar_x0 = width - 160;
  L.bar_x1 = width - 130;
  L.bar_y0 = top + 30;
  L.bar_y1 = bottom - 30;
}

// The world box shown (the user's view, or `all`), laid out in the image.
void set_view(ImageLayout& L, const ImageOptions& opt, const std::array<double, 4>& all) {
  const std::array<double, 4> v = opt.view ? *opt.view : all;
  L.x0 = v[0]; L.x1 = v[1]; L.z0 = v[2]; L.z1 = v[3];
  if (!(L.x1 > L.x0 && L.z1 > L.z0)) throw std::invalid_argument("view must have x1 > x0 and z1 > z0");
  lay_out(L, opt.width, opt.height);
}

// Two renderers: `frame` fills the window (title, colour bar), `renderer` is the data box
// alone, so whatever lies outside the view is clipped by its viewport.
struct Scene {
  DisplayConnection display;  // before the window, so it outlives it (display.hpp)
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> frame, renderer;
  Scene(const ImageLayout& L, const std::string& what) : display(what) {
    set_up_offscreen(window, L.width, L.height, display);
    window->SetNumberOfLayers(2);
    frame->SetLayer(0);
    renderer->SetLayer(1);
    window->AddRenderer(frame);
    window->AddRenderer(renderer);
    frame->SetBackground(background[0] / 255.0, background[1] / 255.0, background[2] / 255.0);
    // the data box: pixel columns px0..px1, rows py0..py1 (from the top)
    const double W = L.width, H = L.height;
    renderer->SetViewport(L.px0 / W, (H - L.py1) / H, L.px1 / W, (H - L.py0) / H);
    const double cx = 0.5 * (L.x0 + L.x1), cz = 0.5 * (L.z0 + L.z1);
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->ParallelProjectionOn();
    cam->SetFocalPoint(cx, cz, 0.0);
    cam->SetPosition(cx, cz, 10.0);
    cam->SetViewUp(0, 1, 0);
    cam->SetParallelScale(0.5 * (L.z1 - L.z0));
    cam->SetClippingRange(1.0, 100.0);
  }
  void add_text(const std::string& s, int x, int y_from_top, int size, bool centred = false) {
    vtkNew<vtkTextActor> t;
    t->SetInput(s.c_str());
    t->GetTextProperty()->SetFontSize(size);
    t->GetTextProperty()->SetColor(0, 0, 0);
    t->GetTextProperty()->SetJustification(centred ? VTK_TEXT_CENTERED : VTK_TEXT_LEFT);
    t->GetTextProperty()->SetVerticalJustification(VTK_TEXT_CENTERED);
    t->SetDisplayPosition(x, window->GetSize()[1] - 1 - y_from_top);
    frame->AddActor2D(t);
  }
  void write(const std::filesystem::path& png) { write_window_png(window, png); }
};

vtkNew<vtkUnsignedCharArray> colour_array(std::size_t n) {
  vtkNew<vtkUnsignedCharArray> c;
  c->SetName("colours");
  c->SetNumberOfComponents(3);
  c->SetNumberOfTuples(static_cast<vtkIdType>(n));
  return c;
}

void add_polydata(Scene& s, vtkPolyData* pd, double point_size = 1, double line_width = 1, const RGB* solid = nullptr) {
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputData(pd);
  if (solid) {
    m->ScalarVisibilityOff();
  } else {
    m->SetColorModeToDirectScalars();
    m->SetScalarModeToUsePointData();
  }
  vtkNew<vtkActor> a;
  a->SetMapper(m);
  a->GetProperty()->SetPointSize(static_cast<float>(point_size));
  a->GetProperty()->SetLineWidth(static_cast<float>(line_width));
  a->GetProperty()->LightingOff();
  if (solid) a->GetProperty()->SetColor((*solid)[0] / 255.0, (*solid)[1] / 255.0, (*solid)[2] / 255.0);
  s.renderer->AddActor(a);
}

void add_bed(Scene& s, const std::vector<std::array<double, 2>>& bed) {
  if (bed.size() < 2) return;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(static_cast<vtkIdType>(bed.size()));
  for (std::size_t i = 0; i < bed.size(); ++i) line->InsertCellPoint(pts->InsertNextPoint(bed[i][0], bed[i][1], 0.01));
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(line);
  add_polydata(s, pd, 1, 3, &bed_grey);
}

// The colour bar: a strip of quads in pixel coordinates, its end and middle values, and
// the field with its units.
void add_colour_bar(Scene& s, const ImageLayout& L) {
  const int n = 256;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> quads;
  auto colours = colour_array(4 * n);
  const int H = L.height;
  for (int i = 0; i < n; ++i) {
    // display y counts from the bottom; the strip runs from bar_y1 (bottom, min) up to bar_y0
    const double y_lo = (H - 1 - L.bar_y1) + double(i) * (L.bar_y1 - L.bar_y0) / n;
    const double y_hi = (H - 1 - L.bar_y1) + double(i + 1) * (L.bar_y1 - L.bar_y0) / n;
    const RGB c = colour_at(L.map, (i + 0.5) / n);
    const vtkIdType p0 = pts->InsertNextPoint(L.bar_x0, y_lo, 0), p1 = pts->InsertNextPoint(L.bar_x1 + 1, y_lo, 0);
    const vtkIdType p2 = pts->InsertNextPoint(L.bar_x1 + 1, y_hi, 0), p3 = pts->InsertNextPoint(L.bar_x0, y_hi, 0);
    const vtkIdType q[4] = {p0, p1, p2, p3};
    quads->InsertNextCell(4, q);
    for (int k = 0; k < 4; ++k) colours->SetTypedTuple(4 * i + k, c.data());
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(quads);
  pd->GetPointData()->SetScalars(colours);
  vtkNew<vtkCoordinate> display;
  display->SetCoordinateSystemToDisplay();
  vtkNew<vtkPolyDataMapper2D> m;
  m->SetInputData(pd);
  m->SetTransformCoordinate(display);
  m->SetColorModeToDirectScalars();
  vtkNew<vtkActor2D> a;
  a->SetMapper(m);
  s.frame->AddActor2D(a);
  char buf[64];
  for (double f : {0.0, 0.5, 1.0}) {
    std::snprintf(buf, sizeof buf, "%.3g", L.range_min + f * (L.range_max - L.range_min));
    s.add_text(buf, L.bar_x1 + 8, static_cast<int>(L.bar_y1 - f * (L.bar_y1 - L.bar_y0)), 16);
  }
  const std::string label = L.field + (L.units.empty() ? "" : " (" + L.units + ")");
  s.add_text(label, (L.bar_x0 + L.bar_x1) / 2, L.bar_y0 - 18, 16, true);
}

std::string default_title(const std::string& what, const ImageLayout& L) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s: %s%s, t = %.4f s", what.c_str(), L.field.c_str(),
                L.units.empty() ? "" : (" (" + L.units + ")").c_str(), L.time);
  return buf;
}

void finish(Scene& s, const ImageLayout& L, const ImageOptions& opt, const std::string& what, const std::filesystem::path& png) {
  add_bed(s, opt.bed);
  add_colour_bar(s, L);
  s.add_text(opt.title.empty() ? default_title(what, L) : opt.title, L.width / 2, 30, 22, true);
  s.write(png);
}

}  // namespace

std::array<int, 2> ImageLayout::pixel(double x, double z) const {
  const double sx = (px1 - px0) / (x1 - x0), sz = (py1 - py0) / (z1 - z0);
  return {static_cast<int>(std::lround(px0 + (x - x0) * sx)), static_cast<int>(std::lround(py1 - (z - z0) * sz))};
}

RGB colour_at(ColourMap map, double t) {
  const std::vector<RGB>& p = map == ColourMap::viridis ? viridis_pts : cool_warm_pts;
  t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  const double s = t * (p.size() - 1);
  const std::size_t i = std::min(p.size() - 2, static_cast<std::size_t>(s));
  const double f = s - i;
  RGB c;
  for (int k = 0; k < 3; ++k) c[k] = static_cast<unsigned char>(std::lround(p[i][k] + f * (p[i + 1][k] - p[i][k])));
  return c;
}

bool is_signed_field(const std::string& name, double min, double max) {
  static const std::vector<std::string> signed_names{"u", "w", "vorticity", "vorticity_particles", "omega", "tau_ss",
                                                     "u_ens", "w_ens", "omega_ens", "u_mean", "w_mean"};
  if (std::find(signed_names.begin(), signed_names.end(), name) != signed_names.end()) return true;
  static const std::vector<std::string> unsigned_names{"speed", "p", "pressure", "rho", "density", "tke", "k_ens",
                                                       "strain_rate", "type", "kernel_sum", "state", "tau_nx", "tau_nz"};
  if (std::find(unsigned_names.begin(), unsigned_names.end(), name) != unsigned_names.end()) return false;
  return min < 0 && max > 0 && -min > 0.25 * max;
}

ImageLayout render_particles(const std::filesystem::path& vtu, const std::filesystem::path& png, const ImageOptions& opt) {
  if (!std::filesystem::exists(vtu)) throw std::runtime_error(vtu.string() + ": no such file");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(vtu.c_str());
  reader->Update();
  vtkUnstructuredGrid* ug = reader->GetOutput();
  if (!ug || ug->GetNumberOfPoints() == 0) throw std::runtime_error(vtu.string() + ": not a particle file (no points)");
  const vtkIdType n = ug->GetNumberOfPoints();
  ImageLayout L;
  L.field = opt.field.empty() ? "speed" : opt.field;
  L.units = L.field == "speed" ? units_of(ug->GetFieldData(), "velocity") : units_of(ug->GetFieldData(), L.field);
  L.time = time_of(ug->GetFieldData());
  const std::vector<double> v = point_values(ug, L.field, vtu.string());
  vtkDataArray* type = ug->GetPointData()->GetArray("type");
  std::vector<char> fluid(n, 1);
  for (vtkIdType i = 0; i < n; ++i) fluid[i] = !type || type->GetTuple1(i) == 0;
  choose_range(L, v, fluid, opt);
  double b[6];
  ug->GetBounds(b);
  // one particle is drawn as a square of its spacing (stored by the writer; else estimated)
  vtkDataArray* sp = ug->GetFieldData()->GetArray("particle_spacing");
  const double dx = sp ? sp->GetTuple1(0) : std::sqrt((b[1] - b[0]) * (b[3] - b[2]) / double(n));
  set_view(L, opt, {b[0] - dx, b[1] + dx, b[2] - dx, b[3] + dx});  // whole particles
  const double scale = (L.px1 - L.px0) / (L.x1 - L.x0);
  const double size = std::max(1.0, std::ceil(1.15 * dx * scale));  // a little overlap: no gaps where the flow stretches
  Scene s(L, "rendering " + png.filename().string());
  for (int pass = 0; pass < 2; ++pass) {  // walls below, fluid on top
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> verts;
    auto colours = colour_array(0);
    for (vtkIdType i = 0; i < n; ++i) {
      if (bool(fluid[i]) != (pass == 1)) continue;
      double p[3];
      ug->GetPoint(i, p);
      const vtkIdType id = pts->InsertNextPoint(p[0], p[1], pass == 1 ? 0.002 : 0.0);
      verts->InsertNextCell(1, &id);
      const RGB c = pass == 1 ? (std::isfinite(v[i]) ? colour_of(L, v[i]) : wall_grey) : wall_grey;
      colours->InsertNextTypedTuple(c.data());
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(pts);
    pd->SetVerts(verts);
    pd->GetPointData()->SetScalars(colours);
    add_polydata(s, pd, size);
  }
  finish(s, L, opt, "particles", png);
  return L;
}

ImageLayout render_grid(const std::filesystem::path& vti, const std::filesystem::path& png, const ImageOptions& opt) {
  if (!std::filesystem::exists(vti)) throw std::runtime_error(vti.string() + ": no such file");
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(vti.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2) throw std::runtime_error(vti.string() + ": not a 2-D grid file");
  ImageLayout L;
  L.field = opt.field.empty() ? "vorticity" : opt.field;
  L.units = units_of(img->GetFieldData(), L.field);
  L.time = time_of(img->GetFieldData());
  const std::vector<double> v = point_values(img, L.field, vti.string());
  vtkDataArray* state = img->GetPointData()->GetArray("state");
  const vtkIdType n = img->GetNumberOfPoints();
  std::vector<char> wet(n, 1);
  for (vtkIdType i = 0; i < n; ++i) {
    const double st = state ? state->GetTuple1(i) : 1.0;
    wet[i] = (st == 1 || st == 2) && std::isfinite(v[i]);
  }
  choose_range(L, v, wet, opt);
  double origin[3], spacing[3];
  img->GetOrigin(origin);
  img->GetSpacing(spacing);
  const int nx = dims[0], nz = dims[1];
  set_view(L, opt, {origin[0], origin[0] + (nx - 1) * spacing[0], origin[1], origin[1] + (nz - 1) * spacing[1]});

  // the wet cells as quads, coloured per node (dry and solid nodes: no cell)
  vtkNew<vtkPoints> pts;
  pts->SetNumberOfPoints(n);
  auto colours = colour_array(n);
  vtkNew<vtkDoubleArray> values;
  values->SetName("value");
  values->SetNumberOfTuples(n);
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      const vtkIdType id = static_cast<vtkIdType>(k) * nx + i;
      pts->SetPoint(id, origin[0] + i * spacing[0], origin[1] + k * spacing[1], 0.0);
      const RGB c = wet[id] ? colour_of(L, v[id]) : background;
      colours->SetTypedTuple(id, c.data());
      values->SetValue(id, wet[id] ? v[id] : 0.0);
    }
  vtkNew<vtkCellArray> quads;
  for (int k = 0; k + 1 < nz; ++k)
    for (int i = 0; i + 1 < nx; ++i) {
      const vtkIdType q[4] = {vtkIdType(k) * nx + i, vtkIdType(k) * nx + i + 1, vtkIdType(k + 1) * nx + i + 1, vtkIdType(k + 1) * nx + i};
      if (wet[q[0]] && wet[q[1]] && wet[q[2]] && wet[q[3]]) quads->InsertNextCell(4, q);
    }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(quads);
  pd->GetPointData()->SetScalars(colours);
  pd->GetPointData()->AddArray(values);
  Scene s(L, "rendering " + png.filename().string());
  add_polydata(s, pd);
  if (opt.contours > 0 && quads->GetNumberOfCells() > 0) {
    vtkNew<vtkPolyData> for_contours;
    for_contours->ShallowCopy(pd);
    for_contours->GetPointData()->SetActiveScalars("value");
    vtkNew<vtkContourFilter> cf;
    cf->SetInputData(for_contours);
    int level = 0;
    for (int c = 1; c <= opt.contours; ++c) {
      const double val = L.range_min + c * (L.range_max - L.range_min) / (opt.contours + 1);
      if (L.map == ColourMap::cool_warm && std::abs(val) < 1e-9 * (L.range_max - L.range_min)) continue;  // no zero line: noise
      cf->SetValue(level++, val);
    }
    cf->Update();
    vtkNew<vtkPolyData> lines;
    lines->ShallowCopy(cf->GetOutput());
    lines->GetPointData()->SetScalars(nullptr);
    // lift the lines above the colour map
    vtkPoints* lp = lines->GetPoints();
    if (lp) {
      vtkNew<vtkPoints> lifted;
      lifted->DeepCopy(lp);
      for (vtkIdType i = 0; i < lifted->GetNumberOfPoints(); ++i) {
        double p[3];
        lifted->GetPoint(i, p);
        lifted->SetPoint(i, p[0], p[1], 0.005);
      }
      lines->SetPoints(lifted);
      const RGB black{0, 0, 0};
      add_polydata(s, lines, 1, 1, &black);
    }
  }
  finish(s, L, opt, "grid", png);
  return L;
}

std::vector<std::pair<double, std::filesystem::path>> read_pvd(const std::filesystem::path& pvd) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(pvd.c_str());
  if (!std::filesystem::exists(pvd) || !parser->Parse()) throw std::runtime_error(pvd.string() + ": cannot read the .pvd collection");
  vtkXMLDataElement* root = parser->GetRootElement();
  vtkXMLDataElement* coll = root ? root->FindNestedElementWithName("Collection") : nullptr;
  if (!coll) throw std::runtime_error(pvd.string() + ": no <Collection> in the .pvd");
  std::vector<std::pair<double, std::filesystem::path>> out;
  for (int i = 0; i < coll->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = coll->GetNestedElement(i);
    const char* file = e->GetAttribute("file");
    double t = 0;
    if (!file || !e->GetScalarAttribute("timestep", t)) throw std::runtime_error(pvd.string() + ": a DataSet without file or timestep");
    out.emplace_back(t, pvd.parent_path() / file);
  }
  return out;
}

}  // namespace surfsph::viz
