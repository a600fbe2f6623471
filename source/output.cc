#include <deal.II/fe/mapping_q_eulerian.h>

#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <spatula/file_output.h>
#include <spatula/output.h>
#include <spatula/strings.h>
#include <spatula/version.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <sstream>

namespace spatula
{
  using namespace dealii;

  namespace
  {
    std::string number(const double x)
    {
      if (!std::isfinite(x))
        return "null";
      std::ostringstream s;
      s << std::setprecision(12) << x;
      return s.str();
    }

    std::string quoted(const std::string &text)
    {
      std::string s = "\"";
      for (const char c : text)
        if (c == '"' || c == '\\')
          s += std::string("\\") + c;
        else if (static_cast<unsigned char>(c) < 0x20)
          {
            char escape[8];
            std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned char>(c));
            s += escape;
          }
        else
          s += c;
      return s + "\"";
    }

    /// A point of the path, with further fields `extra` if given.
    std::string point_json(const StepRecord &r, const std::string &extra = "")
    {
      std::ostringstream s;
      s << "{\"step\": " << r.step << ", \"ubar_nm\": " << number(r.ubar)
        << ", \"theta_sh_deg\": " << number(r.theta_sh)
        << ", \"alpha_deg\": " << number(r.alpha) << ", \"F_res_nN\": " << number(r.F_res)
        << ", \"F_T_nN\": " << number(r.F_T) << ", \"F_N_nN\": " << number(r.F_N)
        << ", \"Pi_int_aJ\": " << number(r.Pi_int) << ", \"Pi_a_aJ\": " << number(r.Pi_a)
        << ", \"uPx_nm\": " << number(r.uPx)
        << ", \"contact_length_nm\": " << number(r.contact_length)
        << ", \"slip_fraction\": " << number(r.slip_fraction)
        << (extra.empty() ? "" : ", " + extra) << "}";
      return s.str();
    }

    /// What makes d the snap-off: the instability after it, its kind, and
    /// why it ended the contact.
    std::string snap_off_json(const RunSummary &s)
    {
      const Jump        &J = s.jumps[s.events.snap_off];
      std::ostringstream why;
      why << std::setprecision(4);
      if (J.after.contact_length == 0.)
        why << "no pad point is in contact after it";
      else
        why << "the force falls to " << 100. * J.after.F_res / J.before.F_res
            << " % of its value at d and the contact from " << J.before.contact_length
            << " to " << J.after.contact_length << " nm";
      return "\"mechanism\": " + quoted(J.kind_name()) +
             ", \"instability\": " + std::to_string(s.events.snap_off) +
             ", \"why\": " + quoted(why.str());
    }

    /// Cauchy stress of the plane-strain neo-Hookean bulk, and J, from the
    /// gradients on the deformed mesh.
    class StressPostprocessor : public DataPostprocessor<2>
    {
    public:
      explicit StressPostprocessor(const NeoHookean<2> &material)
        : material(material)
      {}

      void evaluate_vector_field(const DataPostprocessorInputs::Vector<2> &in,
                                 std::vector<Vector<double>> &out) const override
      {
        for (unsigned int q = 0; q < in.solution_gradients.size(); ++q)
          {
            // The patches are built on the deformed mesh, so the gradients
            // are grad_x u = I - F^{-1}.
            Tensor<2, 2> F_inverse = unit_symmetric_tensor<2>();
            for (unsigned int i = 0; i < 2; ++i)
              F_inverse[i] -= in.solution_gradients[q][i];
            const Tensor<2, 2> F = invert(F_inverse);
            const Tensor<2, 2> s   = material.cauchy(F);
            const double       szz = material.out_of_plane_cauchy(F);
            out[q](0) = s[0][0];
            out[q](1) = s[1][1];
            out[q](2) = s[0][1];
            out[q](3) = szz;
            out[q](4) = std::sqrt(0.5 * ((s[0][0] - s[1][1]) * (s[0][0] - s[1][1]) +
                                         (s[1][1] - szz) * (s[1][1] - szz) +
                                         (szz - s[0][0]) * (szz - s[0][0])) +
                                  3. * s[0][1] * s[0][1]);
            out[q](5) = determinant(F);
          }
      }

      std::vector<std::string> get_names() const override
      {
        return {"sigma_xx_GPa", "sigma_yy_GPa", "sigma_xy_GPa", "sigma_zz_GPa",
                "von_Mises_GPa", "J"};
      }

      UpdateFlags get_needed_update_flags() const override
      {
        return update_gradients;
      }

    private:
      const NeoHookean<2> &material;
    };

    std::string padded(const unsigned int step)
    {
      std::ostringstream s;
      s << std::setw(5) << std::setfill('0') << step;
      return s.str();
    }
  } // namespace

  HistoryWriter::HistoryWriter(const std::string &filename)
    : filename(filename)
  {
    errno = 0;
    out.open(filename, std::ios::binary | std::ios::trunc);
    if (!out)
      throw write_failure(filename);
    append("step,ubar_nm,theta_sh_deg,F_T_nN,F_N_nN,F_res_nN,alpha_deg,Pi_int_aJ,"
           "Pi_a_aJ,D_fric_aJ,W_ext_aJ,uPx_nm,contact_length_nm,slip_fraction,"
           "newton_iterations,step_size_nm,Pi_t_aJ,W_visc_aJ,F_pad_T_nN,F_pad_N_nN,"
           "step_cuts,jump,W_mesh_aJ,n_dofs\n");
  }

  void HistoryWriter::write(const StepRecord &r)
  {
    std::ostringstream row;
    row << r.step << ',' << std::setprecision(12) << r.ubar << ',' << r.theta_sh << ','
        << r.F_T << ',' << r.F_N << ',' << r.F_res << ',' << r.alpha << ',' << r.Pi_int
        << ',' << r.Pi_a << ',' << r.D_fric << ',' << r.W_ext << ',' << r.uPx << ','
        << r.contact_length << ',' << r.slip_fraction << ',' << r.newton_iterations << ','
        << r.step_size << ',' << r.Pi_t << ',' << r.W_visc << ',' << r.F_pad_T << ','
        << r.F_pad_N << ',' << r.step_cuts << ',' << (r.jump ? 1 : 0) << ',' << r.W_mesh << ','
        << r.n_dofs << '\n';
    append(row.str());
  }

  void HistoryWriter::append(const std::string &line)
  {
    errno = 0;
    out.write(line.data(), line.size());
    out.flush();
    if (out)
      {
        complete += line.size();
        return;
      }
    // No cut row stays behind: the file ends with the last whole one.
    const OutputError e = write_failure(filename);
    out.close();
    std::error_code ignored;
    if (std::filesystem::is_regular_file(filename, ignored))
      std::filesystem::resize_file(filename, complete, ignored);
    throw e;
  }

  void print_step(const StepRecord &r, const bool rotating, const double Pi_a0)
  {
    std::cout << "step " << std::setw(5) << r.step << std::fixed << std::setprecision(4);
    if (rotating)
      std::cout << "  theta_sh " << std::setw(9) << r.theta_sh << " deg";
    else
      std::cout << "  ubar " << std::setw(10) << r.ubar << " nm";
    std::cout << "  alpha " << std::setw(8) << r.alpha << " deg"
              << "  F_res " << std::setw(10) << r.F_res << " nN" << std::setprecision(2)
              << "  contact " << std::setw(6) << r.contact_length << " nm" << std::setprecision(4)
              << "  Pi_a/Pi_a0 " << std::setw(6) << (Pi_a0 != 0. ? r.Pi_a / Pi_a0 : 0.)
              << "  newton " << std::setw(2) << r.newton_iterations << "  step "
              << std::setprecision(6) << r.step_size << (r.jump ? "  (jump)" : "")
              << std::defaultfloat << std::endl;
  }

  void print_banner(const std::vector<std::pair<std::string, std::string>> &lines,
                    const bool                                              machine)
  {
    // The version and the thread count vary from build to build and from
    // machine to machine; a run's regression output does without them.
    std::cout << (machine ? version_line() : std::string("spatula")) << "\n";
    for (const auto &[what, text] : lines)
      std::cout << "  " << std::left << std::setw(10) << what + ":" << std::right << text << "\n";
    std::cout << std::flush;
  }

  void print_jump(const Jump &j)
  {
    const bool in_rotation = j.theta_sh > 0 && j.ubar == 0;
    std::cout << "      " << (j.ends_contact ? "snap-off after a " : "") << j.kind_name()
              << " at " << (in_rotation ? "theta_sh " : "ubar ")
              << (in_rotation ? j.theta_sh : j.ubar) << ": F " << j.before.F_res << " -> "
              << j.after.F_res << " nN, contact " << j.before.contact_length << " -> "
              << j.after.contact_length << " nm, released " << j.energy_released
              << " aJ (viscous work " << j.viscous_work << " aJ, " << j.pseudo_steps
              << " pseudo-time steps); eigenvalue ratio before it " << j.eigenvalue_ratio
              << std::endl;
  }

  void print_summary(const RunSummary &s, const bool timings, const std::string &directory)
  {
    const auto &ev = s.events;
    std::cout << "\nstatus: " << s.status;
    if (!s.message.empty())
      std::cout << " (" << s.message << ")";
    std::cout << "\n";
    const std::pair<const char *, const std::optional<StepRecord> *> points[] = {
      {"b (peeling starts)", &ev.b},
      {"c (max F_res)", &ev.c},
      {"d (last attached)", &ev.d},
      {"e (detached)", &ev.e}};
    for (const auto &[name, p] : points)
      if (*p)
        std::cout << "  " << std::left << std::setw(20) << name << std::right << "  ubar "
                  << std::setw(10) << (*p)->ubar << " nm  alpha " << std::setw(10)
                  << (*p)->alpha << " deg  F_res " << std::setw(10) << (*p)->F_res << " nN\n";
    if (ev.d)
      std::cout << "  alpha* = " << std::setprecision(8) << ev.alpha_star
                << " deg (change against the previous final step " << ev.alpha_star_change
                << " deg; eigenvalue ratio at d " << ev.eigenvalue_ratio_at_d << ")\n"
                << std::setprecision(6);
    if (ev.fold)
      std::cout << "  the fold ahead of d, from d and the two states before it: ubar "
                << std::setprecision(10) << ev.fold->ubar << " nm, alpha " << std::setprecision(8)
                << ev.fold->alpha << " deg (alpha* " << std::showpos << ev.fold->alpha - ev.alpha_star
                << std::noshowpos << " deg as the bracket closes)\n"
                << std::setprecision(6);
    const auto n_limit = std::count_if(s.jumps.begin(), s.jumps.end(), [](const Jump &j) {
      return j.kind != Jump::Kind::solver_failure;
    });
    std::cout << "  steps " << s.n_steps << ", Newton iterations " << s.n_newton_iterations
              << " (+ " << s.n_failed_iterations << " in cut steps, "
              << s.n_continuation_iterations << " in continuation), step cuts "
              << s.n_step_cuts << ", jumps " << n_limit << " (+ " << s.jumps.size() - n_limit
              << " solver failures passed), dofs " << s.n_dofs << "\n"
              << "  energy balance error " << s.energy_balance_error << " of W_ext\n";
    if (timings)
      {
        std::cout << "  wall time " << s.wall_time << " s\n";
        for (const auto &t : s.timings)
          std::cout << "    " << std::left << std::setw(28) << t.section << std::right
                    << std::setw(10) << t.seconds << " s " << std::setw(8) << t.calls
                    << " calls\n";
      }
    std::cout << "  results in " << directory << std::endl;
  }

  void write_summary(const std::string &filename,
                     const RunSummary  &s,
                     const std::string &parameters_json)
  {
    std::ostringstream j;
    j << "{\n";
    j << "  \"program\": {\"name\": \"spatula\", \"version\": " << quoted(version())
      << ", \"commit\": " << quoted(git_commit()) << ", \"deal.II\": " << quoted(deal_ii_version())
      << ", \"command_line\": " << quoted(s.command_line) << "},\n";
    j << "  \"status\": " << quoted(s.status) << ",\n";
    if (!s.message.empty())
      j << "  \"message\": " << quoted(s.message) << ",\n";
    const auto &ev = s.events;
    j << "  \"alpha_star_deg\": " << (ev.d ? number(ev.alpha_star) : "null") << ",\n";
    j << "  \"alpha_star_change_deg\": " << (ev.d ? number(ev.alpha_star_change) : "null")
      << ",\n";
    j << "  \"eigenvalue_ratio_at_d\": "
      << (ev.d ? number(ev.eigenvalue_ratio_at_d) : "null") << ",\n";
    j << "  \"fold\": "
      << (ev.fold ? "{\"ubar_nm\": " + number(ev.fold->ubar) +
                      ", \"alpha_deg\": " + number(ev.fold->alpha) + "}" :
                    std::string("null"))
      << ",\n";
    j << "  \"points\": {";
    const std::pair<const char *, const std::optional<StepRecord> *> points[] = {
      {"b", &ev.b}, {"c", &ev.c}, {"d", &ev.d}, {"e", &ev.e}};
    bool first = true;
    for (const auto &[name, p] : points)
      if (*p)
        {
          j << (first ? "\n" : ",\n") << "    \"" << name
            << "\": " << point_json(**p, p == &ev.d ? snap_off_json(s) : "");
          first = false;
        }
    j << (first ? "},\n" : "\n  },\n");
    j << "  \"Pi_a0_aJ\": " << number(s.Pi_a0) << ",\n";
    j << "  \"F_res_max_nN\": " << number(s.F_res_max) << ",\n";
    j << "  \"F_T_max_nN\": " << number(s.F_T_max) << ",\n";
    j << "  \"F_N_max_nN\": " << number(s.F_N_max) << ",\n";
    j << "  \"n_steps\": " << s.n_steps << ",\n";
    j << "  \"n_newton_iterations\": " << s.n_newton_iterations << ",\n";
    j << "  \"n_step_cuts\": " << s.n_step_cuts << ",\n";
    j << "  \"n_failed_iterations\": " << s.n_failed_iterations << ",\n";
    j << "  \"n_continuation_iterations\": " << s.n_continuation_iterations << ",\n";
    const auto n_failures = std::count_if(s.jumps.begin(), s.jumps.end(), [](const Jump &J) {
      return J.kind == Jump::Kind::solver_failure;
    });
    j << "  \"n_jumps\": " << s.jumps.size() - n_failures << ",\n";
    j << "  \"n_traversed_failures\": " << n_failures << ",\n";
    const auto side = [](const Jump::Side &x) {
      std::ostringstream o;
      o << "\"alpha_deg\": " << number(x.alpha) << ", \"F_res_nN\": " << number(x.F_res)
        << ", \"contact_length_nm\": " << number(x.contact_length)
        << ", \"Pi_a_ratio\": " << number(x.Pi_a_ratio);
      return o.str();
    };
    j << "  \"instabilities\": [";
    for (unsigned int i = 0; i < s.jumps.size(); ++i)
      {
        const Jump &J = s.jumps[i];
        j << (i ? ",\n" : "\n") << "    {\"kind\": " << quoted(J.kind_name())
          << ", \"ubar_nm\": " << number(J.ubar) << ", \"theta_sh_deg\": " << number(J.theta_sh)
          << ", " << side(J.before) << ", \"after\": {" << side(J.after) << "}"
          << ", \"energy_released_aJ\": " << number(J.energy_released)
          << ", \"viscous_work_aJ\": " << number(J.viscous_work)
          << ", \"adhesion_energy_change_aJ\": " << number(J.adhesion_energy_change)
          << ", \"pseudo_steps\": " << J.pseudo_steps
          << ", \"eigenvalue_ratio\": " << number(J.eigenvalue_ratio)
          << ", \"ends_contact\": " << (J.ends_contact ? "true" : "false") << "}";
      }
    j << (s.jumps.empty() ? "],\n" : "\n  ],\n");
    if (ev.d)
      {
        const auto &e = s.evidence;
        j << "  \"alpha_star_evidence\": {\"mechanism\": "
          << quoted(s.jumps[ev.snap_off].kind_name())
          << ", \"F_res_at_d_nN\": " << number(ev.d->F_res)
          << ", \"contact_length_at_d_nm\": " << number(ev.d->contact_length)
          << ", \"Pi_a_ratio_at_d\": " << number(ev.d->Pi_a / s.Pi_a0)
          << ", \"alpha_max_after_c_deg\": " << number(e.alpha_max_after_c)
          << ", \"ubar_of_alpha_max_nm\": " << number(e.ubar_of_alpha_max)
          << ", \"uPx_rate_at_d\": " << number(e.uPx_rate_at_d)
          << ", \"pad_slides_at_d\": " << (e.pad_slides_at_d ? "true" : "false") << "},\n";
      }
    j << "  \"energy_balance_error\": " << number(s.energy_balance_error) << ",\n";
    j << "  \"n_dofs\": " << s.n_dofs << ",\n";
    j << "  \"n_mesh_changes\": " << s.n_mesh_changes << ",\n";
    j << "  \"wall_time_s\": " << number(s.wall_time) << ",\n";
    j << "  \"timings\": {";
    for (unsigned int i = 0; i < s.timings.size(); ++i)
      j << (i ? ",\n" : "\n") << "    " << quoted(s.timings[i].section)
        << ": {\"wall_time_s\": " << number(s.timings[i].seconds)
        << ", \"calls\": " << s.timings[i].calls << "}";
    j << (s.timings.empty() ? "},\n" : "\n  },\n");
    j << "  \"parameters\": " << (parameters_json.empty() ? "{}" : parameters_json) << "\n";
    j << "}\n";

    write_atomically(filename, valid_utf8(j.str()));
  }

  VtuWriter::VtuWriter(const std::string &directory)
    : directory(directory)
  {}

  void VtuWriter::write(const unsigned int       step,
                        const double             time,
                        const Discretisation<2> &disc,
                        const NeoHookean<2>     &material,
                        const Vector<double>    &u,
                        const PadField          &pad)
  {
    // The bulk in the deformed configuration (deal.II's Eulerian mapping),
    // as Lagrange cells of the element's degree, so that ParaView draws the
    // cells' true edges; the displacement is written too.
    {
      const MappingQEulerian<2> deformed(disc.fe.degree, disc.dof_handler, u);
      DataOut<2>                data_out;
      data_out.attach_dof_handler(disc.dof_handler);
      const std::vector<std::string> names(2, "displacement_nm");
      const std::vector<DataComponentInterpretation::DataComponentInterpretation>
        interpretation(2, DataComponentInterpretation::component_is_part_of_vector);
      data_out.add_data_vector(u, names, DataOut<2>::type_dof_data, interpretation);
      StressPostprocessor stress(material);
      data_out.add_data_vector(u, stress);
      data_out.build_patches(deformed, disc.fe.degree, DataOut<2>::curved_inner_cells);
      DataOutBase::VtkFlags flags(time, step);
      flags.write_higher_order_cells = disc.fe.degree > 1;
      data_out.set_flags(flags);
      std::ostringstream out;
      data_out.write_vtu(out);
      write_atomically(directory + "/" + file_name("solution", step), out.str());
    }

    {
      // The pad as one polyline through its contact points, ordered by X.
      std::vector<unsigned int> order(pad.x.size());
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](const unsigned a, const unsigned b) {
        return disc.pad.X[a][0] < disc.pad.X[b][0];
      });
      std::ostringstream out;
      out << std::setprecision(10);
      out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
             "version=\"0.1\" byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
          << "<Piece NumberOfPoints=\"" << order.size() << "\" NumberOfCells=\"1\">\n"
          << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
             "format=\"ascii\">\n";
      for (const auto q : order)
        out << pad.x[q][0] << ' ' << pad.x[q][1] << " 0\n";
      out << "</DataArray></Points>\n<Cells>\n"
          << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      for (unsigned int i = 0; i < order.size(); ++i)
        out << i << ' ';
      out << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
             "format=\"ascii\">"
          << order.size() << "</DataArray>\n"
          << "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">4</DataArray>\n"
          << "</Cells>\n<PointData Scalars=\"gap_nm\">\n";
      const auto array = [&](const char *name, const auto &value) {
        out << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
        for (const auto q : order)
          out << value(q) << '\n';
        out << "</DataArray>\n";
      };
      array("X_nm", [&](unsigned q) { return disc.pad.X[q][0]; });
      array("gap_nm", [&](unsigned q) { return pad.x[q][1]; });
      for (const auto &[name, values] : pad.fields)
        array(name.c_str(), [&](unsigned q) { return values[q]; });
      out << "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
      write_atomically(directory + "/" + file_name("pad", step), out.str());
    }

    // One record per step (the events may repeat a step of the interval).
    records.erase(std::remove_if(records.begin(), records.end(),
                                 [&](const auto &r) { return r.first == step; }),
                  records.end());
    records.emplace_back(step, time);
    std::sort(records.begin(), records.end());
    for (const char *part : {"solution", "pad"})
      {
        std::vector<std::pair<double, std::string>> times_and_names;
        for (const auto &[s, t] : records)
          times_and_names.emplace_back(t, file_name(part, s));
        std::ostringstream pvd;
        DataOutBase::write_pvd_record(pvd, times_and_names);
        write_atomically(directory + "/" + part + ".pvd", pvd.str());
      }
  }

  std::string VtuWriter::file_name(const std::string &part, const unsigned int step)
  {
    return part + "-" + padded(step) + ".vtu";
  }
} // namespace spatula
