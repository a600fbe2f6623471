#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <spatula/parameters.h>
#include <spatula/strings.h>

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numeric>
#include <set>
#include <iomanip>
#include <regex>
#include <sstream>

namespace spatula
{
  using dealii::ParameterHandler;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  namespace
  {
    /// Collapse deal.II's multi-line exception text into one line.
    std::string one_line(const std::string &text)
    {
      std::string out;
      bool        space = false;
      for (const char c : text)
        if (std::isspace(static_cast<unsigned char>(c)))
          space = true;
        else
          {
            if (space && !out.empty())
              out += ' ';
            out += c;
            space = false;
          }
      return out;
    }

    /// A default as the .prm file shows it: the shortest text that reads
    /// back as the same number, exponents without sign or padding (1e+06 -> 1e6).
    std::string text(const double x)
    {
      std::string t;
      for (int digits = 6; digits <= 17; ++digits)
        {
          std::ostringstream s;
          s << std::setprecision(digits) << x;
          t = s.str();
          if (std::stod(t) == x)
            break;
        }
      return std::regex_replace(t, std::regex(R"(e\+?(-?)0*(\d))"), "e$1$2");
    }
    std::string text(const unsigned int n)
    {
      return std::to_string(n);
    }
    std::string text(const bool b)
    {
      return b ? "true" : "false";
    }
    std::string text(const std::string &s)
    {
      return s;
    }

    /// The names of a selection's values, in the order the .prm file lists
    /// them: the pattern, the default and the parsing all read this table.
    template <typename E>
    using Names = std::vector<std::pair<E, std::string>>;

    const Names<Parameters::LoadingType> loading_types = {{Parameters::LoadingType::I, "I"},
                                                          {Parameters::LoadingType::II, "II"},
                                                          {Parameters::LoadingType::III, "III"}};
    const Names<Parameters::RotationCentre> rotation_centres = {
      {Parameters::RotationCentre::midpoint, "midpoint"},
      {Parameters::RotationCentre::corner_R, "R"}};
    const Names<Parameters::Strategy> strategies = {{Parameters::Strategy::newton, "newton"},
                                                    {Parameters::Strategy::linesearch, "linesearch"}};
    const Names<Parameters::Damping> dampings = {{Parameters::Damping::lumped_mass, "lumped mass"},
                                                 {Parameters::Damping::uniform, "uniform"}};
    const Names<Parameters::PathFollowing::Through> throughs = {
      {Parameters::PathFollowing::Through::snap_off, "snap-off"},
      {Parameters::PathFollowing::Through::first_limit_point, "first limit point"}};
    const Names<Parameters::PathFollowing::Friction> branch_frictions = {
      {Parameters::PathFollowing::Friction::return_map, "return map"},
      {Parameters::PathFollowing::Friction::frozen, "frozen"}};
    const Names<Parameters::DirectSolverKind> direct_solvers = {
      {Parameters::DirectSolverKind::automatic, "auto"},
      {Parameters::DirectSolverKind::mumps, "MUMPS"},
      {Parameters::DirectSolverKind::umfpack, "UMFPACK"},
      {Parameters::DirectSolverKind::klu, "KLU"}};

    template <typename E>
    dealii::Patterns::Selection selection(const Names<E> &names)
    {
      std::string options;
      for (const auto &[value, name] : names)
        options += (options.empty() ? "" : "|") + name;
      return dealii::Patterns::Selection(options);
    }

    template <typename E>
    std::string name(const Names<E> &names, const E e)
    {
      for (const auto &[value, n] : names)
        if (value == e)
          return n;
      return "";
    }

    /// The value of a name the pattern has accepted.
    template <typename E>
    E value(const Names<E> &names, const std::string &n)
    {
      for (const auto &[value, name] : names)
        if (name == n)
          return value;
      return names.front().first;
    }

    std::string format_number(const double x)
    {
      std::ostringstream s;
      s << x;
      return s.str();
    }

    /// Range checks that patterns cannot express (strict bounds, relations).
    void require(const bool         ok,
                 const std::string &entry,
                 const double       value,
                 const std::string &allowed)
    {
      if (!ok)
        throw InputError("entry '" + entry + "' = " + format_number(value) +
                         " is out of range; allowed: " + allowed);
    }

    /// A deal.II pattern description in words.
    std::string describe_pattern(const std::string &pattern)
    {
      std::smatch m;
      if (std::regex_search(pattern, m, std::regex(R"(\[Selection ([^\]]*)\])")))
        {
          std::string options = m[1];
          while (!options.empty() && options.back() == ' ')
            options.pop_back();
          return "one of " + std::regex_replace(options, std::regex(R"(\|)"), ", ");
        }
      if (pattern.find("[Bool") != std::string::npos)
        return "true or false";
      if (std::regex_search(pattern, m, std::regex(R"(\[Integer range (\S+)\.\.\.(\S+))")))
        return "an integer in [" + std::string(m[1]) + ", " +
               (std::string(m[2]) == "2147483647" ? std::string("inf") :
                                                     std::string(m[2])) +
               "]";
      if (std::regex_search(pattern, m, std::regex(R"(\[Double (\S+)\.\.\.(\S+))")))
        {
          const std::string lo = m[1], hi = m[2];
          if (lo == "-MAX_DOUBLE" && hi == "MAX_DOUBLE")
            return "a floating point number";
          return "a number in [" + (lo == "-MAX_DOUBLE" ? "-inf" : lo) + ", " +
                 (hi == "MAX_DOUBLE" ? "inf" : hi) + "]";
        }
      return pattern;
    }

    /// The "subsection/.../entry" that a line of a .prm file sets.
    std::string entry_at_line(const std::string &filename,
                              const unsigned int line_number)
    {
      std::ifstream            in(filename);
      std::vector<std::string> path;
      std::string              line;
      const std::regex         sub(R"(^\s*subsection\s+(.*?)\s*$)");
      const std::regex         end(R"(^\s*end\s*$)");
      const std::regex         set(R"(^\s*set\s+(.*?)\s*=)");
      for (unsigned int n = 1; std::getline(in, line); ++n)
        {
          line = line.substr(0, line.find('#'));
          std::smatch m;
          if (std::regex_search(line, m, sub))
            path.push_back(m[1]);
          else if (std::regex_search(line, end) && !path.empty())
            path.pop_back();
          else if (n == line_number && std::regex_search(line, m, set))
            {
              std::string full;
              for (const auto &p : path)
                full += p + "/";
              return full + std::string(m[1]);
            }
        }
      return "";
    }

    /// Every "Subsection/Entry" the program declares.
    std::vector<std::string> declared_entries()
    {
      ParameterHandler prm;
      AllParameters::declare(prm);
      std::ostringstream json;
      prm.print_parameters(json, ParameterHandler::ShortJSON);
      boost::property_tree::ptree tree;
      std::istringstream          in(json.str());
      boost::property_tree::read_json(in, tree);
      std::vector<std::string> entries;
      for (const auto &[section, content] : tree)
        for (const auto &[entry, value] : content)
          entries.push_back(section + "/" + entry);
      return entries;
    }

    /// Edit distance of two names, case and spaces aside.
    unsigned int distance(const std::string &a, const std::string &b)
    {
      const auto fold = [](const std::string &s) {
        std::string f;
        for (const unsigned char c : s)
          if (!std::isspace(c))
            f += std::tolower(c);
        return f;
      };
      const std::string x = fold(a), y = fold(b);
      std::vector<unsigned int> row(y.size() + 1);
      std::iota(row.begin(), row.end(), 0u);
      for (std::size_t i = 1; i <= x.size(); ++i)
        {
          unsigned int diagonal = row[0];
          row[0]                = i;
          for (std::size_t j = 1; j <= y.size(); ++j)
            {
              const unsigned int above = row[j];
              row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (x[i - 1] != y[j - 1])});
              diagonal = above;
            }
        }
      return row.back();
    }

    /// "; did you mean 'A' or 'B'?" with the nearest declared names (of
    /// subsections, or of entries), or a pointer to the listing.
    std::string did_you_mean(const std::string &name, const bool subsection = false)
    {
      std::vector<std::pair<unsigned int, std::string>> near;
      std::set<std::string> seen;
      for (const auto &entry : declared_entries())
        {
          const std::string candidate = subsection ? entry.substr(0, entry.find('/')) : entry;
          if (!seen.insert(candidate).second)
            continue;
          // Without a subsection the entry name alone is compared.
          const std::string compared =
            name.find('/') == std::string::npos && !subsection ?
              candidate.substr(candidate.find('/') + 1) :
              candidate;
          const unsigned int d = distance(name, compared);
          if (d <= std::max<std::size_t>(2, name.size() / 4))
            near.emplace_back(d, candidate);
        }
      std::sort(near.begin(), near.end());
      if (near.empty())
        return " (see spatula --print-parameters)";
      std::string text = "; did you mean '" + near[0].second + "'";
      for (std::size_t k = 1; k < std::min<std::size_t>(near.size(), 3); ++k)
        text += " or '" + near[k].second + "'";
      return text + "?";
    }

    /// Turn a deal.II parser exception into one line naming entry and values.
    std::string explain_parse_error(const std::string &message,
                                    const std::string &filename)
    {
      const std::string text = one_line(message);
      std::smatch       m;
      if (std::regex_search(
            text,
            m,
            std::regex(
              R"(Line <(\d+)> of file <[^>]*>: The entry value <?\s*(.*?)\s*>? for the entry named <?\s*(.*?)\s*>? does not match the given pattern:? <?\s*(.*?)>?\s*$)")))
        {
          const unsigned int line  = std::stoul(m[1]);
          std::string        entry = entry_at_line(filename, line);
          if (entry.empty())
            entry = m[3];
          return filename + ":" + std::string(m[1]) + ": entry '" + entry +
                 "' has the value '" + std::string(m[2]) +
                 "'; allowed: " + describe_pattern(m[4]);
        }
      if (std::regex_search(text,
                            m,
                            std::regex(R"(Line <(\d+)> of file <[^>:]*>?:? (.*)$)")))
        {
          const std::string line = m[1], rest = m[2];
          std::smatch       n;
          if (std::regex_search(rest, n, std::regex(R"(No entry with name <(.*)> was declared)")))
            {
              std::string entry = entry_at_line(filename, std::stoul(line));
              if (entry.empty())
                entry = n[1];
              return filename + ":" + line + ": there is no entry '" + entry + "'" +
                     did_you_mean(entry);
            }
          if (std::regex_search(rest, n, std::regex(R"(no such subsection to be entered: (.*))")))
            return filename + ":" + line + ": there is no subsection '" + std::string(n[1]) +
                   "'" + did_you_mean(std::string(n[1]), true);
          return filename + ":" + line + ": " + rest;
        }
      return filename + ": " + text;
    }

    void set_override(ParameterHandler &prm, const std::string &assignment)
    {
      const auto eq = assignment.find('=');
      if (eq == std::string::npos)
        throw InputError("--set '" + assignment +
                         "': expected \"Subsection/Entry=value\"");
      const std::string path  = assignment.substr(0, eq);
      const std::string value = assignment.substr(eq + 1);
      const auto        slash = path.rfind('/');
      const std::string entry =
        slash == std::string::npos ? path : path.substr(slash + 1);

      std::vector<std::string> sections;
      if (slash != std::string::npos)
        {
          std::istringstream s(path.substr(0, slash));
          for (std::string part; std::getline(s, part, '/');)
            sections.push_back(part);
        }

      unsigned int entered = 0;
      try
        {
          for (const auto &s : sections)
            {
              prm.enter_subsection(s);
              ++entered;
            }
          // enter_subsection() creates missing subsections silently, so an
          // unknown path shows up only as an undeclared entry.
          prm.set(entry, value);
        }
      catch (const dealii::ExceptionBase &e)
        {
          std::ostringstream info;
          e.print_info(info);
          for (; entered > 0; --entered)
            prm.leave_subsection();
          const std::string text = info.str();
          if (text.find("does not match the given pattern") != std::string::npos)
            {
              std::smatch m;
              std::regex_search(text, m, std::regex(R"(pattern <(.*)>)"));
              throw InputError("--set: entry '" + path + "' has the value '" +
                               value + "'; allowed: " + describe_pattern(m[1]));
            }
          throw InputError("--set: there is no entry '" + path + "'" + did_you_mean(path));
        }
      for (; entered > 0; --entered)
        prm.leave_subsection();
    }
  } // namespace

  namespace Parameters
  {
    void Geometry::declare(ParameterHandler &prm)
    {
      const Geometry d;
      prm.enter_subsection("Geometry");
      prm.declare_entry("Length",
                        text(d.length),
                        Double(0),
                        "Length L of the strip in nm (> 0). The strip occupies "
                        "0 <= X <= L, d_eq <= Y <= d_eq + Height.");
      prm.declare_entry("Height",
                        text(d.height),
                        Double(0),
                        "Thickness h of the strip in nm (> 0).");
      prm.declare_entry(
        "Pad fraction",
        text(d.pad_fraction),
        Double(0, 1),
        "Fraction of the bottom face, from the left end P, that is the "
        "adhesive pad PQ; the rest QR is the shaft. In (0, 1]. Q must fall "
        "on a mesh vertex.");
      prm.declare_entry(
        "Width",
        text(d.width),
        Double(0),
        "Out-of-plane width w_pad in nm (> 0). Reported forces and energies "
        "are the per-depth values times this width; the default makes the "
        "pad area 150 nm x 330.16 nm = 49 524 nm^2.");
      prm.leave_subsection();
    }

    void Geometry::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      length       = prm.get_double("Length");
      height       = prm.get_double("Height");
      pad_fraction = prm.get_double("Pad fraction");
      width        = prm.get_double("Width");
      prm.leave_subsection();
      require(length > 0, "Geometry/Length", length, "a length > 0 nm");
      require(height > 0, "Geometry/Height", height, "a thickness > 0 nm");
      require(pad_fraction > 0 && pad_fraction <= 1,
              "Geometry/Pad fraction",
              pad_fraction,
              "a fraction in (0, 1]");
      require(width > 0, "Geometry/Width", width, "a width > 0 nm");
    }

    void Material::declare(ParameterHandler &prm)
    {
      const Material d;
      prm.enter_subsection("Material");
      prm.declare_entry("Young's modulus",
                        text(d.youngs_modulus),
                        Double(0),
                        "Young's modulus E in GPa (> 0) of the compressible "
                        "neo-Hookean bulk (plane strain).");
      prm.declare_entry("Poisson's ratio",
                        text(d.poisson_ratio),
                        Double(-1, 0.5),
                        "Poisson's ratio nu, in (-1, 0.5). Lame constants: "
                        "mu = E/(2(1+nu)), lambda = 2 mu nu/(1-2nu).");
      prm.leave_subsection();
    }

    void Material::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Material");
      youngs_modulus = prm.get_double("Young's modulus");
      poisson_ratio  = prm.get_double("Poisson's ratio");
      prm.leave_subsection();
      require(youngs_modulus > 0,
              "Material/Young's modulus",
              youngs_modulus,
              "a modulus > 0 GPa");
      require(poisson_ratio > -1 && poisson_ratio < 0.5,
              "Material/Poisson's ratio",
              poisson_ratio,
              "a ratio in (-1, 0.5)");
    }

    void Adhesion::declare(ParameterHandler &prm)
    {
      const Adhesion d;
      prm.enter_subsection("Adhesion");
      prm.declare_entry("Enabled",
                        text(d.enabled),
                        Bool(),
                        "Whether the pad feels the coarse-grained Lennard-Jones "
                        "adhesion of the substrate (Sauer & Li). Off: the term "
                        "is neither allocated nor assembled.");
      prm.declare_entry("Hamaker constant",
                        text(d.hamaker),
                        Double(0),
                        "Hamaker constant A_H in aJ (1e-18 J), > 0. The "
                        "reference value 1e-19 J is 0.1 aJ.");
      prm.declare_entry("d0",
                        text(d.d0),
                        Double(0),
                        "Length scale d0 of the Lennard-Jones law in nm (> 0); "
                        "the equilibrium gap is d_eq = 15^(-1/6) d0.");
      prm.leave_subsection();
    }

    void Adhesion::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Adhesion");
      enabled = prm.get_bool("Enabled");
      hamaker = prm.get_double("Hamaker constant");
      d0      = prm.get_double("d0");
      prm.leave_subsection();
      require(hamaker > 0, "Adhesion/Hamaker constant", hamaker, "a value > 0 aJ");
      require(d0 > 0, "Adhesion/d0", d0, "a length > 0 nm");
    }

    void Friction::declare(ParameterHandler &prm)
    {
      const Friction d;
      prm.enter_subsection("Friction");
      prm.declare_entry("Enabled",
                        text(d.enabled),
                        Bool(),
                        "Whether the pad feels adhesive friction (Model EA of "
                        "Mergel et al. 2019). Needs Adhesion/Enabled = true, "
                        "since the sliding threshold is set by the adhesion "
                        "traction. Off: no friction history is allocated.");
      prm.declare_entry("Coefficient",
                        text(d.coefficient),
                        Double(0),
                        "Friction coefficient mu_s (>= 0) of the sliding "
                        "threshold T_sl = mu_s [T_n(d) - T_n(d_cut)].");
      prm.declare_entry(
        "s_cut",
        text(d.s_cut),
        Double(0, 1),
        "Position of the friction cut-off between d_eq (0) and d_max (1): "
        "d_cut = s_cut d_max + (1 - s_cut) d_eq. In [0, 1]. The choice 1 is "
        "the program's default; 0.5 is the main alternative.");
      prm.declare_entry("Penalty",
                        text(d.penalty),
                        Double(0),
                        "Penalty stiffness eps_t of the regularised sticking "
                        "constraint in GPa/nm (> 0); 100 E / 1 nm by default. "
                        "Results must not depend on it.");
      prm.declare_entry("Cut-off smoothing",
                        text(d.cut_off_smoothing),
                        Double(0, 0.1),
                        "Width delta in nm, in [0, 0.1], below d_cut over which the "
                        "sliding threshold is blended to zero by a cubic, so that "
                        "it has no kink at d_cut. 0 is Model EA as published. "
                        "Not for s_cut = 0: the attached pad rests within delta "
                        "of d_cut = d_eq there, and 0.01 nm takes so much of the "
                        "threshold away that alpha* rises by 28 degrees "
                        "(doc/model.md); use Minimum stick width.");
      prm.declare_entry("Minimum stick width",
                        text(d.minimum_stick_width),
                        Double(0, 0.01),
                        "Smallest width g_min in nm, in [0, 0.01], of the stick region "
                        "|g| < max(T_sl / eps_t, g_min): points whose threshold "
                        "T_sl is below eps_t g_min stick on the softer spring "
                        "T_sl / g_min. 0 is Model EA as published. With s_cut = 0 "
                        "the threshold vanishes where the pad rests and such points "
                        "flip their slip direction between Newton iterations, so "
                        "that runs stall; 1e-4 lets them detach, with alpha* "
                        "within 0.01 degrees of 1e-3 (doc/model.md).");
      prm.leave_subsection();
    }

    void Friction::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Friction");
      enabled     = prm.get_bool("Enabled");
      coefficient = prm.get_double("Coefficient");
      s_cut       = prm.get_double("s_cut");
      penalty     = prm.get_double("Penalty");
      cut_off_smoothing   = prm.get_double("Cut-off smoothing");
      minimum_stick_width = prm.get_double("Minimum stick width");
      prm.leave_subsection();
      require(coefficient >= 0,
              "Friction/Coefficient",
              coefficient,
              "a coefficient >= 0");
      require(s_cut >= 0 && s_cut <= 1, "Friction/s_cut", s_cut, "a value in [0, 1]");
      require(penalty > 0, "Friction/Penalty", penalty, "a stiffness > 0 GPa/nm");
      require(cut_off_smoothing >= 0 && cut_off_smoothing <= 0.1,
              "Friction/Cut-off smoothing",
              cut_off_smoothing,
              "a width in [0, 0.1] nm");
      require(minimum_stick_width >= 0 && minimum_stick_width <= 0.01,
              "Friction/Minimum stick width",
              minimum_stick_width,
              "a width in [0, 0.01] nm");
    }

    double Loading::pull_angle() const
    {
      return type == LoadingType::III ? shaft_angle : peeling_angle;
    }

    double Loading::rotation_angle() const
    {
      return type == LoadingType::I ? 0. : shaft_angle;
    }

    void Loading::declare(ParameterHandler &prm)
    {
      const Loading d;
      prm.enter_subsection("Loading");
      prm.declare_entry(
        "Type",
        name(loading_types, d.type),
        selection(loading_types),
        "Loading type. I: pull RS at the peeling angle. II: rotate RS by the "
        "shaft angle, then pull at the peeling angle (90 in the study). "
        "III: rotate RS by the shaft angle, then pull along the rotated "
        "shaft (peeling angle = shaft angle).");
      prm.declare_entry("Peeling angle",
                        text(d.peeling_angle),
                        Double(0, 180),
                        "Angle theta_p of the pull in degrees, in [0, 180], "
                        "from +x (towards the shaft end) to +y. Types I and II; Type III "
                        "ignores it and pulls along the shaft.");
      prm.declare_entry("Shaft angle",
                        text(d.shaft_angle),
                        Double(0, 180),
                        "Rigid counter-clockwise rotation theta_sh of RS in "
                        "degrees, in [0, 180], applied before the pull. Types "
                        "II and III; must be 0 for Type I.");
      prm.declare_entry("Rotation centre",
                        name(rotation_centres, d.rotation_centre),
                        selection(rotation_centres),
                        "Point about which RS is rotated: midpoint (the "
                        "midpoint of RS, the default) or R (the corner R, "
                        "bottom right).");
      prm.declare_entry("Maximum displacement",
                        text(d.maximum_displacement),
                        Double(0),
                        "Largest pull displacement ubar of RS in nm (> 0). "
                        "Generous by default: a run should end on detachment.");
      prm.leave_subsection();
    }

    void Loading::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Loading");
      type                 = value(loading_types, prm.get("Type"));
      peeling_angle        = prm.get_double("Peeling angle");
      shaft_angle          = prm.get_double("Shaft angle");
      rotation_centre      = value(rotation_centres, prm.get("Rotation centre"));
      maximum_displacement = prm.get_double("Maximum displacement");
      prm.leave_subsection();
      require(peeling_angle >= 0 && peeling_angle <= 180,
              "Loading/Peeling angle",
              peeling_angle,
              "an angle in [0, 180] degrees");
      require(shaft_angle >= 0 && shaft_angle <= 180,
              "Loading/Shaft angle",
              shaft_angle,
              "an angle in [0, 180] degrees");
      require(type != LoadingType::I || shaft_angle == 0,
              "Loading/Shaft angle",
              shaft_angle,
              "0 for Loading/Type = I (use Type II or III to rotate the shaft)");
      require(maximum_displacement > 0,
              "Loading/Maximum displacement",
              maximum_displacement,
              "a displacement > 0 nm");
    }

    void StepControl::declare(ParameterHandler &prm)
    {
      const StepControl d;
      prm.enter_subsection("Step control");
      prm.declare_entry("Initial step",
                        text(d.initial_step),
                        Double(0),
                        "First increment of the pull displacement in nm (> 0).");
      prm.declare_entry(
        "Minimum step",
        text(d.minimum_step),
        Double(0),
        "Smallest increment in nm (> 0). The snap-off point d is bracketed "
        "by cutting the step down to this size.");
      prm.declare_entry("Maximum step",
                        text(d.maximum_step),
                        Double(0),
                        "Largest increment in nm (>= Minimum step).");
      prm.declare_entry("Growth factor",
                        text(d.growth_factor),
                        Double(1),
                        "Factor (>= 1) by which the step grows after an easy "
                        "step (at most 'Easy iterations' Newton iterations).");
      prm.declare_entry("Cut factor",
                        text(d.cut_factor),
                        Double(0, 1),
                        "Factor in (0, 1) by which a failed step is cut before "
                        "it is retried from the last converged state.");
      prm.declare_entry("Easy iterations",
                        text(d.easy_iterations),
                        Integer(0),
                        "A converged step with at most this many Newton "
                        "iterations lets the next step grow.");
      prm.declare_entry("Rotation step",
                        text(d.rotation_step),
                        Double(0),
                        "Initial increment of the shaft rotation in degrees "
                        "(> 0); it adapts like the pull increment.");
      prm.declare_entry(
        "Jump step",
        text(d.jump_step),
        Double(0),
        "When a step this small (nm) still fails, the stepper tries to pass "
        "the instability by continuation. If that ends attached, it was an "
        "intermediate jump; if it ends detached, the step is cut on down to "
        "'Minimum step' to bracket d. Between Minimum step and Initial step.");
      prm.declare_entry(
        "Jump energy",
        text(d.jump_energy),
        Double(0),
        "A converged step counts as a jump over an instability when it releases "
        "more than this fraction (> 0) of |Pi_a0|: the external work of the "
        "step minus the change of stored energy and the friction dissipation. "
        "Such a step is cut like a failed one, so that no instability is "
        "stepped over unrecorded.");
      prm.declare_entry(
        "Jump peel rate",
        text(d.jump_peel_rate),
        Double(1),
        "A converged step also counts as a jump when it changes Pi_a more than "
        "this factor (> 1) times as fast, per unit load, as the step before "
        "(plus the jump energy): when the pad slides, friction books the "
        "energy a local snap releases, and only the sudden loss of contact "
        "shows it. Such a leap would land on another branch of the "
        "path-dependent friction problem.");
      prm.declare_entry(
        "Leap departure",
        text(d.leap_departure),
        Double(0),
        "A converged step also counts as a jump when Newton took its solution "
        "farther from the predictor than the predictor went from the last "
        "state, by this factor (> 0, l2 norms): on the path the ratio is a "
        "few per cent (the predictor is exact to first order), at a kink of "
        "the path (points switching between stick and slip) up to 1.3 "
        "whatever the step, where Newton converged across a snap-through "
        "onto another branch 2-12 (doc/model.md). Such a step is cut, and "
        "passed by continuation at the jump step.");
      prm.declare_entry(
        "Leap velocity drop",
        text(d.leap_velocity_drop),
        Double(1),
        "A converged step also counts as a jump when the tangent velocity "
        "du/ds at its solution is this factor (> 1) smaller than at the last "
        "state (l2 norms): du/ds grows without bound towards a limit point, "
        "so a step that passed one lands where it is far smaller, also when "
        "the predictor itself pointed across. Measured across folds: 0.21 "
        "(Type II at 75 degrees, 240 x 12 cells of degree 1) and 0.34 (the "
        "same on 120 x 6 cells refined once); along paths, also just before "
        "and after a fold, 0.76-3.05. The default 2 lies between the two in "
        "the geometric mean (doc/model.md).");
      prm.leave_subsection();
    }

    void StepControl::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Step control");
      initial_step    = prm.get_double("Initial step");
      minimum_step    = prm.get_double("Minimum step");
      maximum_step    = prm.get_double("Maximum step");
      growth_factor   = prm.get_double("Growth factor");
      cut_factor      = prm.get_double("Cut factor");
      easy_iterations = prm.get_integer("Easy iterations");
      rotation_step   = prm.get_double("Rotation step");
      jump_step       = prm.get_double("Jump step");
      jump_energy     = prm.get_double("Jump energy");
      jump_peel_rate  = prm.get_double("Jump peel rate");
      leap_departure  = prm.get_double("Leap departure");
      leap_velocity_drop = prm.get_double("Leap velocity drop");
      prm.leave_subsection();
      require(initial_step > 0,
              "Step control/Initial step",
              initial_step,
              "an increment > 0 nm");
      require(minimum_step > 0 && minimum_step <= initial_step,
              "Step control/Minimum step",
              minimum_step,
              "an increment in (0, Initial step]");
      require(maximum_step >= initial_step,
              "Step control/Maximum step",
              maximum_step,
              "an increment >= Initial step");
      require(growth_factor >= 1,
              "Step control/Growth factor",
              growth_factor,
              "a factor >= 1");
      require(cut_factor > 0 && cut_factor < 1,
              "Step control/Cut factor",
              cut_factor,
              "a factor in (0, 1)");
      require(rotation_step > 0,
              "Step control/Rotation step",
              rotation_step,
              "an increment > 0 degrees");
      require(jump_peel_rate > 1,
              "Step control/Jump peel rate",
              jump_peel_rate,
              "a factor > 1");
      require(leap_velocity_drop > 1,
              "Step control/Leap velocity drop",
              leap_velocity_drop,
              "a factor > 1");
      require(leap_departure > 0,
              "Step control/Leap departure",
              leap_departure,
              "a factor > 0");
      require(jump_energy > 0,
              "Step control/Jump energy",
              jump_energy,
              "a fraction > 0");
      require(jump_step >= minimum_step && jump_step <= initial_step,
              "Step control/Jump step",
              jump_step,
              "an increment in [Minimum step, Initial step]");
    }

    void Mesh::declare(ParameterHandler &prm)
    {
      const Mesh d;
      prm.enter_subsection("Mesh");
      prm.declare_entry("Cells along length",
                        text(d.cells_along_length),
                        Integer(1),
                        "Number of cells along the strip (>= 1). Q must be a "
                        "vertex: Pad fraction x this number must be an integer.");
      prm.declare_entry("Cells through height",
                        text(d.cells_through_height),
                        Integer(1),
                        "Number of cells through the thickness (>= 1).");
      prm.declare_entry("Polynomial degree",
                        text(d.polynomial_degree),
                        Integer(1),
                        "Degree p of the FE_Q displacement elements (>= 1).");
      prm.declare_entry(
        "Pad quadrature points",
        text(d.pad_quadrature_points),
        Integer(1),
        "Gauss points per pad face for the contact terms (>= 1). The "
        "adhesion traction is steep, so the pad needs more than the bulk.");
      prm.declare_entry("Adaptive refinement",
                        text(d.adaptive_refinement),
                        Bool(),
                        "Refine the cells near the peel front, and coarsen "
                        "them again once it has moved on (needs adhesion). "
                        "The cell counts above are then the coarse mesh. "
                        "After a mesh change the load step is solved again.");
      prm.declare_entry("Refinement levels",
                        text(d.refinement_levels),
                        Integer(1, 8),
                        "Levels of refinement at the peel front above the "
                        "coarse mesh (1 to 8): the cells there are 2^levels "
                        "times smaller.");
      prm.declare_entry("Refinement band",
                        text(d.refinement_band),
                        Double(0.),
                        "Width in nm (> 0, reference configuration) around "
                        "the cohesive zone (the pad points where the adhesion "
                        "attracts with at least 1 % of its largest traction) "
                        "that is refined to the top level; each further band "
                        "of this width is one level coarser.");
      prm.declare_entry("Bulk refinement threshold",
                        text(d.bulk_refinement_threshold),
                        Double(0.),
                        "theta >= 0 of the bulk error estimate (Kelly, on the "
                        "displacement), which refines cells away from the front "
                        "too: a cell gets the level at which its estimated error "
                        "is at most theta times that of the worst cell refined "
                        "to the top level (errors scaled as h^(p+1)). 0 leaves "
                        "the estimate out (not computed); doc/accuracy-cost.md "
                        "has what it buys.");
      prm.declare_entry("Refinement interval",
                        text(d.refinement_interval),
                        Integer(1),
                        "Converged load steps between two checks whether the "
                        "mesh still follows the front (>= 1).");
      prm.leave_subsection();
    }

    void Mesh::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Mesh");
      cells_along_length    = prm.get_integer("Cells along length");
      cells_through_height  = prm.get_integer("Cells through height");
      polynomial_degree     = prm.get_integer("Polynomial degree");
      pad_quadrature_points = prm.get_integer("Pad quadrature points");
      adaptive_refinement   = prm.get_bool("Adaptive refinement");
      refinement_levels     = prm.get_integer("Refinement levels");
      refinement_band       = prm.get_double("Refinement band");
      refinement_interval   = prm.get_integer("Refinement interval");
      bulk_refinement_threshold = prm.get_double("Bulk refinement threshold");
      prm.leave_subsection();
      if (!(refinement_band > 0.))
        throw InputError("entry 'Mesh/Refinement band' = " + format_number(refinement_band) +
                         "; allowed: a width in nm > 0");
    }

    void Solver::declare(ParameterHandler &prm)
    {
      const Solver d;
      prm.enter_subsection("Solver");
      prm.declare_entry("Solution strategy",
                        name(strategies, d.strategy),
                        selection(strategies),
                        "KINSOL strategy: newton (full Newton), or linesearch "
                        "(Newton with a line search).");
      prm.declare_entry("Direct solver",
                        name(direct_solvers, d.direct_solver),
                        selection(direct_solvers),
                        "The sparse direct solver of each Newton iteration; "
                        "all three give the same solutions to round-off. "
                        "auto: KLU on meshes of fewer than 12000 unknowns, "
                        "MUMPS (on one MPI rank of its own) on larger ones, "
                        "which is what was measured fastest: at the default "
                        "resolution MUMPS makes a run 1.4 x faster than "
                        "UMFPACK, on the coarse meshes KLU does "
                        "(doc/performance.md).");
      prm.declare_entry("Maximum Newton iterations",
                        text(d.max_newton_iterations),
                        Integer(1),
                        "Newton iterations per load step (>= 1) before the "
                        "step counts as failed and is cut.");
      prm.declare_entry(
        "Residual tolerance",
        text(d.residual_tolerance),
        Double(0),
        "Convergence: max-norm of the nodal residual per unit depth, in "
        "nN/nm (> 0). For scale: the work of adhesion is 0.03 nN/nm.");
      prm.declare_entry("Step tolerance",
                        text(d.step_tolerance),
                        Double(0),
                        "KINSOL's scaled step tolerance in nm (> 0); keep it "
                        "far below the residual tolerance.");
      prm.declare_entry(
        "Divergence factor",
        text(d.divergence_factor),
        Double(1),
        "A Newton solve is abandoned when its residual grows by this factor "
        "(> 1) over the first residual of the step.");
      prm.declare_entry(
        "Stagnation iterations",
        text(d.stagnation_iterations),
        Integer(1),
        "A Newton solve that has taken this many iterations (>= 1) and whose "
        "residual is still above its first one is abandoned; the step is cut.");
      prm.declare_entry(
        "Active set iterations",
        text(d.active_set_iterations),
        Integer(0),
        "When Newton fails with friction on at a step that may not be cut any "
        "further, the step is solved again with every pad point held on its "
        "stick/slip branch and the branches updated from the solution, up to "
        "this many times (0 = never) or until they return to a set held "
        "before (a cycle), before it counts as an instability.");
      prm.leave_subsection();
    }

    void Solver::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Solver");
      strategy      = value(strategies, prm.get("Solution strategy"));
      direct_solver = value(direct_solvers, prm.get("Direct solver"));
      max_newton_iterations = prm.get_integer("Maximum Newton iterations");
      residual_tolerance    = prm.get_double("Residual tolerance");
      step_tolerance        = prm.get_double("Step tolerance");
      divergence_factor     = prm.get_double("Divergence factor");
      stagnation_iterations = prm.get_integer("Stagnation iterations");
      active_set_iterations = prm.get_integer("Active set iterations");
      prm.leave_subsection();
      require(residual_tolerance > 0,
              "Solver/Residual tolerance",
              residual_tolerance,
              "a tolerance > 0 nN/nm");
      require(step_tolerance > 0,
              "Solver/Step tolerance",
              step_tolerance,
              "a tolerance > 0 nm");
      require(divergence_factor > 1,
              "Solver/Divergence factor",
              divergence_factor,
              "a factor > 1");
    }

    void Continuation::declare(ParameterHandler &prm)
    {
      const Continuation d;
      prm.enter_subsection("Continuation");
      prm.declare_entry(
        "Enabled",
        text(d.enabled),
        Bool(),
        "Pass instabilities by pseudo-transient continuation: implicit "
        "pseudo-time steps with an artificial viscosity driven to zero. Off: "
        "the run ends at the first instability.");
      prm.declare_entry(
        "Damping",
        name(dampings, d.damping),
        selection(dampings),
        "The operator M of the pseudo-time flow M du/dt = -R(u) that decides "
        "where an instability lands (doc/model.md). lumped mass: the "
        "row-sum lumped mass matrix, as in damped dynamics (the physical "
        "choice); uniform: the same weight on every free dof (the program "
        "before version 2, whose flow path depends on the element degree "
        "and the refinement).");
      prm.declare_entry(
        "Initial viscosity",
        text(d.initial_viscosity),
        Double(0),
        "Artificial viscosity c of the first pseudo-time step (> 0): the "
        "viscous force is c E M (u - u_prev), E the Young's modulus and M "
        "the damping, scaled so that it is 1 per dof of an interior node "
        "of the coarse mesh of degree 1.");
      prm.declare_entry(
        "Pseudo step length",
        text(d.pseudo_step_length),
        Double(0),
        "How far (max norm) a pseudo-time step should move the strip, in cell "
        "lengths (> 0); the viscosity adapts to it after every pseudo step.");
      prm.declare_entry(
        "Initial push",
        text(d.initial_push),
        Double(0),
        "Past a limit point, continuation starts with a push along the softest "
        "mode of this fraction of the pseudo step length (>= 0): large enough "
        "to leave the saddle quickly, small enough to stay in its basin.");
      prm.declare_entry("Maximum pseudo steps",
                        text(d.max_pseudo_steps),
                        Integer(1),
                        "Pseudo-time steps allowed for one jump (>= 1). The flow onto "
                        "a re-attached branch takes up to about 420 (Types II and III at "
                        "55-75 degrees); a pass that runs out ends the run as failed.");
      prm.declare_entry(
        "Contact loss fraction",
        text(d.contact_loss_fraction),
        Double(0, 1),
        "An instability (a limit point, or a jump the continuation finds) "
        "ends the load-bearing contact, and so is the snap-off with d the "
        "state before it, when it leaves no pad point in contact, or when it "
        "shrinks the contact and the force of the grip after it is below "
        "this fraction of the force before it. In (0, 1). Snap-offs take "
        "the force to 5-30 % of its value at d, the jumps that re-attach or "
        "shorten the contact keep 60-110 % (doc/model.md).");
      prm.declare_entry(
        "Detached fraction",
        text(d.detached_fraction),
        Double(0, 1),
        "Path following ends its branch once |Pi_a| has fallen below this "
        "fraction of |Pi_a0| (not a branch through the first limit point, "
        "which may re-attach past it), or no pad point is in contact. In "
        "(0, 1). It "
        "decides neither d nor where an instability lands (doc/model.md).");
      prm.leave_subsection();
    }

    void Continuation::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Continuation");
      enabled           = prm.get_bool("Enabled");
      damping           = value(dampings, prm.get("Damping"));
      initial_viscosity = prm.get_double("Initial viscosity");
      pseudo_step_length = prm.get_double("Pseudo step length");
      initial_push       = prm.get_double("Initial push");
      max_pseudo_steps  = prm.get_integer("Maximum pseudo steps");
      contact_loss_fraction = prm.get_double("Contact loss fraction");
      detached_fraction = prm.get_double("Detached fraction");
      prm.leave_subsection();
      require(initial_viscosity > 0,
              "Continuation/Initial viscosity",
              initial_viscosity,
              "a value > 0");
      require(initial_push >= 0,
              "Continuation/Initial push",
              initial_push,
              "a fraction >= 0");
      require(pseudo_step_length > 0,
              "Continuation/Pseudo step length",
              pseudo_step_length,
              "a length > 0 cells");
      require(contact_loss_fraction > 0 && contact_loss_fraction < 1,
              "Continuation/Contact loss fraction",
              contact_loss_fraction,
              "a fraction in (0, 1)");
      require(detached_fraction > 0 && detached_fraction < 1,
              "Continuation/Detached fraction",
              detached_fraction,
              "a fraction in (0, 1)");
    }

    void PathFollowing::declare(ParameterHandler &prm)
    {
      const PathFollowing d;
      prm.enter_subsection("Path following");
      prm.declare_entry(
        "Enabled",
        text(d.enabled),
        Bool(),
        "At the snap-off, also trace the equilibrium branch through it by "
        "arc-length control (the pull a second unknown, |du| fixed per step), "
        "from a state before d until the strip is detached, into branch.csv. "
        "The displacement-controlled run, history.csv and alpha* stay as "
        "they are. The branch past d is sensitive to round-off (stick/slip "
        "switching in the remaining contact): it was verified with "
        "Solver/Direct solver = UMFPACK (doc/verification.md).");
      prm.declare_entry("Through",
                        name(throughs, d.through),
                        selection(throughs),
                        "The instability to trace the branch through: the "
                        "snap-off, or the first limit point of the pull (where "
                        "a jump may land on a re-attached branch, doc/results.md). "
                        "Either way the run then goes on as without it.");
      prm.declare_entry("Friction along the branch",
                        name(branch_frictions, d.friction),
                        selection(branch_frictions),
                        "return map: each pad point sticks or slips along the "
                        "branch as the friction law says, so that the branch "
                        "depends on the way it is traced (a reversed pull makes "
                        "slipping points stick), and it has a kink wherever a "
                        "point switches. frozen: the friction state of the "
                        "branch's start is held along all of it (sticking points "
                        "stay springs on their anchors, slipping points slide at "
                        "the threshold in their direction, points out of contact "
                        "at the start carry no tangential force, also where they "
                        "come back into contact): one smooth problem, whose "
                        "branch can be followed through folds and back "
                        "(doc/model.md, \"Path following\"). Without friction "
                        "in the scene the two are the same.");
      prm.declare_entry("Start before d",
                        text(d.start_before_d),
                        Double(0),
                        "The traced branch starts at the last converged state "
                        "at least this far (nm of pull, >= 0) before d, so that "
                        "it retraces the displacement-controlled path up to d.");
      prm.declare_entry("Arc step",
                        text(d.arc_step),
                        Double(0),
                        "First arc-length step, in nm of pull along the "
                        "tangent (> 0); it grows after easy steps, up to 20 "
                        "times, and is halved after a failure.");
      prm.declare_entry("Maximum steps",
                        text(d.max_steps),
                        Integer(1),
                        "Arc-length steps allowed for the branch (>= 1).");
      prm.leave_subsection();
    }

    void PathFollowing::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Path following");
      enabled        = prm.get_bool("Enabled");
      through        = value(throughs, prm.get("Through"));
      friction       = value(branch_frictions, prm.get("Friction along the branch"));
      start_before_d = prm.get_double("Start before d");
      arc_step       = prm.get_double("Arc step");
      max_steps      = prm.get_integer("Maximum steps");
      prm.leave_subsection();
      require(start_before_d >= 0,
              "Path following/Start before d",
              start_before_d,
              "a length >= 0 nm");
      require(arc_step > 0, "Path following/Arc step", arc_step, "a length > 0 nm");
    }

    void Output::declare(ParameterHandler &prm)
    {
      const Output d;
      prm.enter_subsection("Output");
      prm.declare_entry("Directory",
                        text(d.directory),
                        dealii::Patterns::Anything(),
                        "Directory for history.csv, summary.json and the "
                        "VTU/PVD files; created if missing. Relative paths "
                        "are relative to the working directory.");
      prm.declare_entry("VTU interval",
                        text(d.vtu_interval),
                        Integer(0),
                        "Write solution-NNNNN.vtu (bulk) and pad-NNNNN.vtu "
                        "(contact) every this many converged steps, plus the "
                        "events b, c, d and e, listed in solution.pvd and pad.pvd "
                        "(doc/paraview.md); 0 = no VTU output.");
      prm.declare_entry("Checkpoint interval",
                        text(d.checkpoint_interval),
                        Integer(0),
                        "Write checkpoint.bin every this many converged steps "
                        "and when a signal stops the run; `spatula --resume "
                        "SCENE.prm` goes on from it as if the run had not "
                        "stopped. Removed when the run ends. 0 = none.");
      prm.declare_entry("Verbose",
                        text(d.verbose),
                        Bool(),
                        "Print one progress line per converged step.");
      prm.declare_entry("Timings",
                        text(d.timings),
                        Bool(),
                        "Print what depends on the machine and the build: the "
                        "wall times at the end of a run, and the version and "
                        "thread count in the start-up banner (tests switch this "
                        "off to compare output).");
      prm.leave_subsection();
    }

    void Output::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Output");
      directory    = prm.get("Directory");
      vtu_interval = prm.get_integer("VTU interval");
      checkpoint_interval = prm.get_integer("Checkpoint interval");
      verbose      = prm.get_bool("Verbose");
      timings      = prm.get_bool("Timings");
      prm.leave_subsection();
      if (directory.empty())
        throw InputError("entry 'Output/Directory' is empty; allowed: a "
                         "directory path");
    }
  } // namespace Parameters

  void AllParameters::declare(ParameterHandler &prm)
  {
    Parameters::Geometry::declare(prm);
    Parameters::Material::declare(prm);
    Parameters::Adhesion::declare(prm);
    Parameters::Friction::declare(prm);
    Parameters::Loading::declare(prm);
    Parameters::StepControl::declare(prm);
    Parameters::Mesh::declare(prm);
    Parameters::Solver::declare(prm);
    Parameters::Continuation::declare(prm);
    Parameters::PathFollowing::declare(prm);
    Parameters::Output::declare(prm);
  }

  void AllParameters::parse(ParameterHandler &prm)
  {
    geometry.parse(prm);
    material.parse(prm);
    adhesion.parse(prm);
    friction.parse(prm);
    loading.parse(prm);
    step_control.parse(prm);
    mesh.parse(prm);
    solver.parse(prm);
    continuation.parse(prm);
    path_following.parse(prm);
    output.parse(prm);

    const double q_cells = geometry.pad_fraction * mesh.cells_along_length;
    if (std::abs(q_cells - std::round(q_cells)) > 1e-8 * q_cells)
      throw InputError(
        "entry 'Mesh/Cells along length' = " +
        std::to_string(mesh.cells_along_length) +
        " puts Q between mesh vertices; allowed: a number of cells n with "
        "n x Geometry/Pad fraction (" +
        format_number(geometry.pad_fraction) + ") an integer");
    // Cells that cannot resolve the adhesion's cohesive zone (a few nm)
    // make no run mean anything (a Length of 1e308 nm would take 1e5 steps
    // without a force).
    const double cell = std::max(geometry.length / mesh.cells_along_length,
                                 geometry.height / mesh.cells_through_height);
    if (!(cell <= 20. * adhesion.d0))
      throw InputError("the cells of 'Geometry/Length' / 'Mesh/Cells along length' and "
                       "'Geometry/Height' / 'Mesh/Cells through height' are " +
                       format_number(cell) + " nm; allowed: at most 20 'Adhesion/d0' (" +
                       format_number(20. * adhesion.d0) + " nm), which resolves the cohesive zone");
    if (friction.enabled && !adhesion.enabled)
      throw InputError("entry 'Friction/Enabled' = true needs "
                       "'Adhesion/Enabled' = true (Model EA's sliding threshold "
                       "is set by the adhesion traction); allowed: false");
    if (mesh.adaptive_refinement && !adhesion.enabled)
      throw InputError("entry 'Mesh/Adaptive refinement' = true needs "
                       "'Adhesion/Enabled' = true (the mesh follows the cohesive zone "
                       "of the adhesion); allowed: false");

    std::ostringstream s, p;
    prm.print_parameters(s, ParameterHandler::ShortJSON);
    json = s.str();
    prm.print_parameters(p, ParameterHandler::ShortPRM);
    prm_text = p.str();
  }

  AllParameters AllParameters::defaults()
  {
    return read("");
  }

  namespace
  {
    /// The scene file's text, without a UTF-8 byte order mark.
    std::string scene_text(const std::string &filename)
    {
      if (std::filesystem::is_directory(filename))
        throw InputError("the scene file '" + filename +
                         "' is a directory; allowed: a .prm or .json file");
      std::ifstream in(filename, std::ios::binary);
      if (!in)
        throw InputError("cannot open the scene file '" + filename +
                         "' (missing or unreadable)");
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (!in.good() && !in.eof())
        throw InputError("cannot read the scene file '" + filename + "'");
      if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)
        text.erase(0, 3);
      return text;
    }

    /**
     * Every value that reads as a number must be a normal double or 0:
     * deal.II's patterns accept subnormals and numbers that underflow
     * (1e-310, 1e-400), which its conversion then refuses, and no length or
     * modulus of a scene is meaningful there.
     */
    void require_representable(const ParameterHandler &prm)
    {
      std::ostringstream json;
      prm.print_parameters(json, ParameterHandler::ShortJSON);
      // Only the numbers are read: strings that are not UTF-8 (a directory
      // name) must not stop the parser.
      boost::property_tree::ptree tree;
      std::istringstream          in(valid_utf8(json.str()));
      boost::property_tree::read_json(in, tree);
      const std::function<void(const boost::property_tree::ptree &, const std::string &)> visit =
        [&](const boost::property_tree::ptree &t, const std::string &path) {
          for (const auto &[key, child] : t)
            {
              const std::string entry = path.empty() ? key : path + "/" + key;
              if (!child.empty())
                {
                  visit(child, entry);
                  continue;
                }
              const std::string value = child.data();
              char             *end   = nullptr;
              errno                   = 0;
              const double x          = std::strtod(value.c_str(), &end);
              const bool   number     = end != value.c_str() &&
                                  std::all_of(static_cast<const char *>(end), value.c_str() + value.size(),
                                              [](unsigned char c) { return std::isspace(c); });
              if (number && (errno == ERANGE || (x != 0. && std::abs(x) < DBL_MIN)))
                throw InputError("entry '" + entry + "' has the value '" + value +
                                 "', which no double represents exactly (it under- or "
                                 "overflows); allowed: 0 or a magnitude in [2.2e-308, 1.8e308]");
            }
        };
      visit(tree, "");
    }

    /// Declare every entry, read the scene file (none: the defaults) and
    /// apply the overrides in order.
    void load(ParameterHandler               &prm,
              const std::string              &filename,
              const std::vector<std::string> &overrides)
    {
      AllParameters::declare(prm);
      if (!filename.empty())
        {
          std::istringstream in(scene_text(filename));
          try
            {
              if (std::filesystem::path(filename).extension() == ".json")
                prm.parse_input_from_json(in, false);
              else
                prm.parse_input(in, filename, "", false);
            }
          catch (const dealii::ExceptionBase &e)
            {
              std::ostringstream info;
              e.print_info(info);
              throw InputError(explain_parse_error(info.str(), filename));
            }
          catch (const std::exception &e)
            {
              throw InputError(filename + ": " + one_line(e.what()));
            }
        }
      for (const auto &o : overrides)
        set_override(prm, o);
      require_representable(prm);
    }
  } // namespace

  AllParameters AllParameters::read(const std::string              &filename,
                                    const std::vector<std::string> &overrides)
  {
    ParameterHandler prm;
    load(prm, filename, overrides);
    AllParameters p;
    p.parse(prm);
    return p;
  }

  void print_parameters(std::ostream                   &out,
                        const std::string              &filename,
                        const std::vector<std::string> &overrides,
                        const std::string              &format)
  {
    ParameterHandler prm;
    load(prm, filename, overrides);
    // The same checks as a run, so that a listing never shows a scene that
    // would be refused.
    AllParameters().parse(prm);
    prm.print_parameters(out, format == "json" ? ParameterHandler::JSON : ParameterHandler::PRM);
  }
} // namespace spatula
