#include "app/export/export_data.hpp"

namespace footnav::app {

QString estimatorLabel(EstimatorId id) { return QString::fromLatin1(estimatorName(id)).toUpper(); }

std::uint32_t estimatorRgb(EstimatorId id) {
  switch (id) {
    case EstimatorId::Ins:
      return 0xE06C1F;  // orange
    case EstimatorId::Kf:
      return 0x2F7ED8;  // blue
    case EstimatorId::Oekf:
      return 0x1EA05A;  // green
  }
  return 0x000000;
}

}  // namespace footnav::app
