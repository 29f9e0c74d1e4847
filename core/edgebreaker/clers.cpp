// The clers symbols' letters (see clers.h).
#include "edgebreaker/clers.h"

namespace sww {

char clers_char(Clers symbol) {
  switch (symbol) {
    case Clers::kC:
      return 'C';
    case Clers::kL:
      return 'L';
    case Clers::kE:
      return 'E';
    case Clers::kR:
      return 'R';
    case Clers::kS:
      return 'S';
    case Clers::kM:
      return 'M';
  }
  return '?';
}

}  // namespace sww
