// The `lampyris` Python module (python/README.md): scenes loaded once and run many times,
// results as NumPy arrays, the command line's files and verdicts.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "lampyris/run/version.h"

PYBIND11_MODULE(lampyris, m) {
  using namespace lampyris::python;
  m.doc() =
      "Lampyris: automotive signal-lamp simulation.\n\n"
      "    scene = lampyris.Scene.load('lamp.yaml')\n"
      "    scene.sources['led1'].flux_lm = 7.0\n"
      "    result = scene.run(max_seconds=30, seed=1)\n"
      "    result.intensity.cd, result.check().verdict, result.save('out')\n\n"
      "Lengths in mm, angles in degrees, flux in lm, intensity in cd, luminance in cd/m².";
  m.attr("__version__") = lampyris::app::kLampyrisVersion;
  bindErrors(m);
  bindSources(m);
  bindMaterials(m);
  bindVerdicts(m);
  bindLamp(m);
  bindReceivers(m);
  bindResults(m);
  bindScene(m);
}
