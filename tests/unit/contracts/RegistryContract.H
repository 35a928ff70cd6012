#pragma once
// For the contract tests of a model family: one test instance per registered model name
// (INSTANTIATE_TEST_SUITE_P over Family::Registry::names()), each needing a sample from the
// test file's own name -> samples map. A registered name without samples fails every test of the
// family, saying where to add one; a sample under a name nothing registers is reported too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <string>
#include <vector>

namespace sgf::test {

/// A gtest-safe test name from a registry name (anything but letters and digits becomes '_').
inline std::string registryParamName(const ::testing::TestParamInfo<std::string>& info) {
    std::string n = info.param;
    for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return n;
}

template <class Sample> using SampleTable = std::map<std::string, std::vector<Sample>>;

/// Fixture: all() holds the samples of the registered name GetParam().
template <class Sample> class RegistryContract : public ::testing::TestWithParam<std::string> {
protected:
    RegistryContract(const SampleTable<Sample>& table, std::string file) : table_(table), file_(std::move(file)) {}
    void SetUp() override {
        auto it = table_.find(GetParam());
        if (it == table_.end() || it->second.empty())
            FAIL() << "model '" << GetParam() << "' registered but has no contract sample in " << file_ << ": add one";
        samples_ = &it->second;
    }
    const std::vector<Sample>& all() const { return *samples_; }

private:
    const SampleTable<Sample>& table_;
    std::string file_;
    const std::vector<Sample>* samples_ = nullptr;
};

/// Every name of the table is registered (a typo or a renamed model would test nothing).
template <class Sample> void expectEverySampleRegistered(const SampleTable<Sample>& table,
                                                         const std::vector<std::string>& names,
                                                         const std::string& file) {
    EXPECT_FALSE(names.empty()) << "nothing registered";
    for (const auto& kv : table)
        EXPECT_NE(std::find(names.begin(), names.end(), kv.first), names.end())
            << file << " has a sample for '" << kv.first << "', which no model registers";
}

} // namespace sgf::test
