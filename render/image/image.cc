#include "render/image/image.h"
