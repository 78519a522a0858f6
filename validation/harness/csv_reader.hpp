#pragma once
// fast-cpp-csv-parser for the validation cases. Its own error class trips GCC 12's
// -Wstringop-truncation (a strncpy into a fixed buffer); the warning is reported at the
// header's lines, so silencing it around the include silences it for every use.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#include <libfccp/csv.h>
#pragma GCC diagnostic pop
