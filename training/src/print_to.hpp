// printf-style formatting onto a stream: the pipeline steps print their tables in the layouts
// the CLI has always shown, to the stream their caller gives.
#pragma once

#include <iosfwd>

namespace suffusion::training {

void print_to(std::ostream& out, const char* format, ...) __attribute__((format(printf, 2, 3)));

}  // namespace suffusion::training
