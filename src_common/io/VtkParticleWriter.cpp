#include "io/VtkParticleWriter.h"

#include <stdexcept>

#ifdef VRSPH_HAVE_VTK
#include <vtkAOSDataArrayTemplate.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeUInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <cerrno>
#include <cstring>

#include "io/AtomicFile.h"
#endif

namespace vrsph {

#ifdef VRSPH_HAVE_VTK

namespace {

// Copies one per-particle vector into a named VTK array of the matching element type.
template <class ArrayT, class T>
void addPointArray(vtkPointData* pd, const char* name, const std::vector<T>& v) {
  vtkNew<ArrayT> a;
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), v[i]);
  pd->AddArray(a);
}

vtkNew<vtkAOSDataArrayTemplate<real>> vectorArray(const char* name, const std::vector<Real3>& v) {
  vtkNew<vtkAOSDataArrayTemplate<real>> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  real* p = a->GetPointer(0);
  for (std::size_t i = 0; i < v.size(); ++i) {
    p[3 * i] = v[i].x;
    p[3 * i + 1] = v[i].y;
    p[3 * i + 2] = v[i].z;
  }
  return a;
}

// vtkErrorCode's own strings live in CommonMisc, which VRSPH does not link; these are the codes a
// writer sets. Codes below FirstVTKErrorCode are the errno of a failed system call (a full disk's
// ENOSPC).
std::string describeVtkError(unsigned long code) {
  if (code != vtkErrorCode::NoError && code < vtkErrorCode::FirstVTKErrorCode)
    return std::strerror(static_cast<int>(code));
  switch (code) {
    case vtkErrorCode::NoError:
      return "write failed";
    case vtkErrorCode::CannotOpenFileError:
      return "cannot open file";
    case vtkErrorCode::NoFileNameError:
      return "no file name";
    case vtkErrorCode::OutOfDiskSpaceError:
      return "out of disk space";
    default:
      return "VTK error code " + std::to_string(code);
  }
}

template <class T>
void checkLength(const std::vector<T>& v, std::size_t n, const char* name) {
  if (v.size() != n) {
    throw std::invalid_argument("writeVtkParticles: array '" + std::string(name) + "' has " +
                                std::to_string(v.size()) + " elements, expected " + std::to_string(n));
  }
}

}  // namespace

bool vtkAvailable() {
  return true;
}

void writeVtkParticles(const std::string& path, const SnapshotData& data) {
  // VTK prints its own errors as several lines on stderr (a full disk: its source file, line and
  // object address) ahead of ours; the writer's error code below gives the one line instead.
  static const bool silenced = [] {
    vtkObject::GlobalWarningDisplayOff();
    return true;
  }();
  (void)silenced;
  const std::size_t n = data.size();
  checkLength(data.vel, n, "vel");
  checkLength(data.rho, n, "rho");
  checkLength(data.press, n, "press");
  checkLength(data.mk, n, "mk");
  checkLength(data.id, n, "id");
  checkLength(data.type, n, "type");

  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;
  points->SetData(vectorArray("Points", data.pos));
  poly->SetPoints(points);

  // Vertex i is point i: offsets 0..n, connectivity 0..n-1, so ParaView draws the particles
  // without a Glyph or "Points" representation.
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(n + 1));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(n));
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(n); ++i) {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(static_cast<vtkIdType>(n), static_cast<vtkIdType>(n));
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  poly->SetVerts(verts);

  vtkPointData* pd = poly->GetPointData();
  pd->AddArray(vectorArray("Vel", data.vel));
  addPointArray<vtkAOSDataArrayTemplate<real>>(pd, "Rhop", data.rho);
  addPointArray<vtkAOSDataArrayTemplate<real>>(pd, "Press", data.press);
  addPointArray<vtkUnsignedCharArray>(pd, "Type", data.type);
  addPointArray<vtkIntArray>(pd, "Mk", data.mk);
  addPointArray<vtkTypeUInt64Array>(pd, "Idp", data.id);
  addPointArray<vtkIntArray>(pd, "Subdomain", std::vector<int>(n, data.subdomain));

  vtkNew<vtkDoubleArray> time;
  time->SetName("TimeValue");
  time->SetNumberOfTuples(1);
  time->SetValue(0, data.time);
  poly->GetFieldData()->AddArray(time);

  writeFileAtomically(path, [&poly, &path](const std::string& tmp) {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();  // raw bytes, not base64
    writer->SetCompressorTypeToZLib();
    writer->SetHeaderTypeToUInt64();  // arrays past 4 GiB
    errno = 0;
    if (writer->Write() != 1 || writer->GetErrorCode() != vtkErrorCode::NoError) {
      const unsigned long code = writer->GetErrorCode();
      std::string why = describeVtkError(code);
      if (errno != 0 && (code == vtkErrorCode::NoError || code >= vtkErrorCode::FirstVTKErrorCode))
        why += std::string(": ") + std::strerror(errno);
      throw std::runtime_error(path + ": VTK writer failed: " + why);
    }
  });
}

#else

bool vtkAvailable() {
  return false;
}

void writeVtkParticles(const std::string&, const SnapshotData&) {
  throw std::runtime_error("VTK output requested but VRSPH was built without VTK");
}

#endif

}  // namespace vrsph
