#pragma once
// Exceptions thrown by the io layer. Both carry one line of text meant for the user.
//
// CaseError: the input (case file, --set override, CSV file, output directory) is wrong. Every rank
// reads the same input, so every rank throws the same CaseError and the driver can exit collectively.
// OutputError: rank 0 could not write an output file; the collective writers broadcast the failure,
// so it is thrown on every rank of the communicator.
#include <stdexcept>
#include <string>

namespace wetdem::io {

class CaseError : public std::runtime_error {
public:
    explicit CaseError(const std::string& message) : std::runtime_error(message) {}
};

class OutputError : public std::runtime_error {
public:
    explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace wetdem::io
