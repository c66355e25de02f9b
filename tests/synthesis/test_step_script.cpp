// The command and heading scripts share their item and step rules (synthesis/step_script.h);
// each refuses a bad value of its own kind, naming the item.
#include <doctest/doctest.h>

#include <string>

#include "synthesis/command_script.h"
#include "synthesis/heading_script.h"
#include "synthesis/step_script.h"

using namespace tdbn;

namespace {

std::string split_error(const std::string& text) {
    auto r = step_script_split(text, "test script");
    return r.ok() ? "" : r.error().message;
}

}  // namespace

TEST_CASE("step scripts: items, steps and a trailing comma") {
    auto r = step_script_split(" a@0 , b:1@12,c@300,", "test script");
    REQUIRE(r.ok());
    REQUIRE(r.value().size() == 3);
    CHECK(r.value()[0].value == "a");
    CHECK(r.value()[1].value == "b:1");
    CHECK(r.value()[1].item == "b:1@12");
    CHECK(r.value()[1].step == 12);
    CHECK(r.value()[2].step == 300);
}

TEST_CASE("step scripts: each broken rule is named") {
    CHECK(split_error("") == "test script is empty");
    CHECK(split_error("  ") == "test script is empty");
    CHECK(split_error("a@0,,b@4").find("empty item") != std::string::npos);
    CHECK(split_error(",a@0").find("empty item") != std::string::npos);
    CHECK(split_error("a@0,b") == "test script: 'b' lacks '@step'");
    CHECK(split_error("a@0,b@") == "test script: bad step '' in 'b@'");
    CHECK(split_error("a@0,b@x") == "test script: bad step 'x' in 'b@x'");
    CHECK(split_error("a@0,b@-3") == "test script: bad step '-3' in 'b@-3'");
    CHECK(split_error("a@0,b@4.5") == "test script: bad step '4.5' in 'b@4.5'");
    CHECK(split_error("a@0,b@99999999999") ==
          "test script: bad step '99999999999' in 'b@99999999999'");
    CHECK(split_error("a@5") == "test script: the first item must be at step 0, not 5");
    CHECK(split_error("a@0,b@10,c@10") == "test script: step 10 is not after step 10");
    CHECK(split_error("a@0,b@10,c@4") == "test script: step 4 is not after step 10");
}

TEST_CASE("command and heading scripts: the shared rules, then their own values") {
    const GaitVocabulary v = gait_vocabulary_reference();
    auto commands = command_script_parse("walk@0,run@100,0.5@200,", v);
    REQUIRE(commands.ok());
    REQUIRE(commands.value().size() == 3);
    CHECK(commands.value()[1].step == 100);
    CHECK(commands.value()[1].command == GaitCommand::single(1));
    CHECK(commands.value()[2].command.weight[1] == doctest::Approx(0.5));
    auto late = command_script_parse("walk@0,run@100,walk@50", v);
    REQUIRE_FALSE(late.ok());
    CHECK(late.error().message == "command script: step 50 is not after step 100");
    auto unknown = command_script_parse("walk@0,hop@10", v);
    REQUIRE_FALSE(unknown.ok());
    CHECK(unknown.error().message.find("unknown gait 'hop'") != std::string::npos);
    // A blend names each gait once: a second weight of the same gait is refused, not summed.
    for (const char* twice : {"walk:0.5+walk:0.5@0", "run+walk:0.2+run:0.3@0"}) {
        auto r = command_script_parse(twice, v);
        REQUIRE_FALSE(r.ok());
        CHECK_MESSAGE(r.error().message.find("is named twice") != std::string::npos, twice);
    }
    CHECK(command_script_parse("walk:0.5+run:0.5@0", v).ok());

    auto headings = heading_script_parse("0@0, 90@150, -45.5@300");
    REQUIRE(headings.ok());
    REQUIRE(headings.value().size() == 3);
    CHECK(headings.value()[2].degrees == -45.5);
    CHECK(headings.value()[2].step == 300);
    auto first = heading_script_parse("90@10");
    REQUIRE_FALSE(first.ok());
    CHECK(first.error().message == "heading script: the first item must be at step 0, not 10");
    for (const char* bad : {"0@0,left@10", "0@0,@10", "0@0,nan@10", "0@0,1e9@10"}) {
        auto r = heading_script_parse(bad);
        REQUIRE_FALSE(r.ok());
        CHECK_MESSAGE(r.error().message.find("bad heading") != std::string::npos, bad);
    }
}
