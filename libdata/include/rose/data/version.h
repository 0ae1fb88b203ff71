#pragma once

namespace rose {

// The toolkit's semantic version, e.g. "0.1.0".
const char* version();
// The git revision the binary was built from (`git describe --always --dirty`), or "unknown".
const char* git_revision();

}  // namespace rose
