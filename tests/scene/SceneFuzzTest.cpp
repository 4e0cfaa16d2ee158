// SPDX-License-Identifier: AGPL-3.0-or-later
// Random damage to a valid scene: whatever the text, fromText succeeds or throws SceneError, on every
// rank alike, and quickly.
#include <gtest/gtest.h>

#include <chrono>
#include <exception>
#include <random>

#include "SceneTestSupport.h"

namespace pibm {
namespace {

// A character to insert or write over another: mostly XML's own, sometimes any byte.
char randomCharacter(std::mt19937& random) {
    static const std::string alphabet = "<>/=\"'&;!?-. \n\tabcxyzRe019eE+,[]";
    std::uniform_int_distribution<int> pick(0, 9);
    if (pick(random) == 0) {
        return static_cast<char>(std::uniform_int_distribution<int>(0, 255)(random));
    }
    return alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(random)];
}

std::string mutated(std::string text, std::mt19937& random) {
    const int changes = std::uniform_int_distribution<int>(1, 4)(random);
    for (int i = 0; i < changes && !text.empty(); ++i) {
        const std::size_t at = std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(random);
        // Deletions, insertions and flips alike; truncations, which seldom leave a loadable scene, rarer.
        const int kind = std::uniform_int_distribution<int>(0, 9)(random);
        if (kind < 3) {
            text.erase(at, 1);
        } else if (kind < 6) {
            text.insert(text.begin() + static_cast<std::ptrdiff_t>(at), randomCharacter(random));
        } else if (kind < 9) {
            text[at] = randomCharacter(random);
        } else {
            text.resize(at);
        }
    }
    return text;
}

TEST(SceneFuzz, DamagedScenesLoadOrThrowSceneError) {
    const SceneSchema schema = test::sampleSchema();
    const std::string original = test::sampleText();
    std::mt19937 random(20240531u);  // the same on every rank: every rank takes part in the same loads
    int loaded = 0;
    int refused = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 2000; ++i) {
        const std::string text = mutated(original, random);
        try {
            const Scene scene = Scene::fromText(text, "fuzz.xml", {}, schema);
            // A scene that loads is usable: its values re-read to the same scene.
            EXPECT_EQ(Scene::fromText(scene.toXml(), "fuzz.xml", {}, schema).values(), scene.values())
                << "mutation " << i << ":\n"
                << text;
            ++loaded;
        } catch (const SceneError&) {
            ++refused;
        } catch (const std::exception& error) {
            ADD_FAILURE() << "mutation " << i << " threw " << error.what() << ":\n" << text;
        } catch (...) {
            ADD_FAILURE() << "mutation " << i << " threw a non-standard exception:\n" << text;
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(loaded + refused, 2000);
    EXPECT_GT(loaded, 0);
    EXPECT_GT(refused, 0);
    RecordProperty("loaded", loaded);
    RecordProperty("refused", refused);
    RecordProperty("seconds", std::to_string(seconds));
}

}  // namespace
}  // namespace pibm
