// ui.cpp - see ui.h. The only C++ of the viewer: Dear ImGui 1.86 from
// Debian (libimgui.a with its GLFW and OpenGL 3 backends). The panel reads
// the method table and the knob table through curvao.h only and edits the
// cao_desc with cao_knob_set, so its ranges are the library's.
#include "ui.h"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <cmath>
#include <cstdio>

bool ui_init(GLFWwindow *win)
{
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini in the user's cwd
    ImGui::StyleColorsDark();
    if (!ImGui_ImplGlfw_InitForOpenGL(win, true))
        return false;
    return ImGui_ImplOpenGL3_Init("#version 450 core");
}

void ui_shutdown(void)
{
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

bool ui_wants_mouse(void)
{
    return ImGui::GetIO().WantCaptureMouse;
}
bool ui_wants_keyboard(void)
{
    return ImGui::GetIO().WantCaptureKeyboard;
}

static bool set_knob(cao_desc *d, cao_knob k, const char *text)
{
    char why[160];
    return cao_knob_set(d, k, text, why, sizeof why) == CAO_OK;
}

bool ui_set_t_h(cao_desc *d, float t_h)
{
    char text[64];
    snprintf(text, sizeof text, "%.9g", (double)t_h);
    return set_knob(d, CAO_KNOB_T_H, text);
}

bool ui_set_t_h_fraction(cao_desc *d, float radius, float fraction)
{
    return ui_set_t_h(d, fraction * radius);
}

// T_h (the paper's threshold, curv-cap and curv-paper): one value, two
// sliders, world units and a fraction of R; 1/20 R .. 4 R, logarithmic.
static bool t_h_widget(cao_desc *d, float radius, double v)
{
    float t_h = (float)v, frac = (float)v / radius;
    bool changed = false;
    if (ImGui::SliderFloat("T_h", &t_h, 0.05f * radius, 4.0f * radius, "%.4f",
                           ImGuiSliderFlags_Logarithmic))
        changed = ui_set_t_h(d, t_h);
    if (ImGui::SliderFloat("T_h / R", &frac, 0.05f, 4.0f, "%.3f",
                           ImGuiSliderFlags_Logarithmic))
        changed = ui_set_t_h_fraction(d, radius, frac);
    return changed;
}

// A numeric knob: a slider (with a checkbox for the special word, e.g.
// step=auto).
static bool number_widget(cao_desc *d, float radius, cao_knob k,
                          const cao_knob_info *ki, double v)
{
    char text[64];
    bool changed = false;
    bool special = ki->special_word && v == ki->special_value;
    if (ki->special_word) {
        bool s = special;
        if (ImGui::Checkbox(ki->special_word, &s) && s != special) {
            snprintf(text, sizeof text, "%g", ki->min > 1 ? ki->min : 1.0);
            changed = set_knob(d, k, s ? ki->special_word : text);
        }
        ImGui::SameLine();
    }
    if (special) {
        ImGui::TextUnformatted(ki->key);
        return changed;
    }
    double shown = v;
    if (ki->zero_stored_as != 0 && v == ki->zero_stored_as)
        shown = 0;
    double lo = ki->min, hi = ki->max;
    if (hi > 1e4) // unbounded: a range a slider can use
        hi = ki->is_integer ? 1000.0 : 4.0 * radius;
    if (ki->is_integer) {
        int iv = (int)shown;
        if (ImGui::SliderInt(ki->key, &iv, (int)lo, (int)hi)) {
            snprintf(text, sizeof text, "%d", iv);
            changed = set_knob(d, k, text);
        }
    } else {
        float fv = (float)shown;
        if (ImGui::SliderFloat(ki->key, &fv, (float)lo, (float)hi, "%.4f")) {
            snprintf(text, sizeof text, "%.9g", (double)fv);
            changed = set_knob(d, k, text);
        }
    }
    return changed;
}

// A knob the method narrows to a few values (curv's slices and steps): a
// combo of those, so that no value the library refuses can be picked.
static bool choice_widget(cao_desc *d, cao_knob k, const cao_knob_info *ki,
                          double v, const double *values, int n)
{
    char cur[32], text[32];
    snprintf(cur, sizeof cur, "%g", v);
    bool changed = false;
    if (ImGui::BeginCombo(ki->key, cur)) {
        for (int i = 0; i < n; i++) {
            snprintf(text, sizeof text, "%g", values[i]);
            if (ImGui::Selectable(text, values[i] == v) && values[i] != v)
                changed = set_knob(d, k, text);
        }
        ImGui::EndCombo();
    }
    return changed;
}

// One knob: a combo for enumerated knobs and for those the method narrows
// to a few values, else a slider (two for T_h).
static bool knob_widget(cao_desc *d, float radius, cao_knob k)
{
    const cao_knob_info *ki = cao_knob_info_of(k);
    if (!ki)
        return false;
    cao_desc filled = *d;
    filled.radius = radius;
    filled = cao_desc_defaults(&filled);
    double v = cao_knob_get(&filled, k);
    ImGui::PushID((int)k);
    bool changed = false;
    double values[4];
    int n_values = cao_knob_values_for(filled.method, k, values, 4);
    if (n_values > 0 && n_values <= 4) {
        changed = choice_widget(d, k, ki, v, values, n_values);
    } else if (ki->names) {
        int n = 0;
        while (ki->names[n])
            n++;
        int cur = (int)v - 1;
        if (cur < 0 || cur >= n)
            cur = 0;
        if (ImGui::BeginCombo(ki->key, ki->names[cur])) {
            for (int i = 0; i < n; i++)
                if (ImGui::Selectable(ki->names[i], i == cur) && i != cur)
                    changed = set_knob(d, k, ki->names[i]);
            ImGui::EndCombo();
        }
    } else if (k == CAO_KNOB_T_H) {
        changed = t_h_widget(d, radius, v);
    } else {
        changed = number_widget(d, radius, k, ki, v);
    }
    // what this method accepts (curv narrows slices and steps to a few values)
    const char *expected = cao_knob_expected_for(filled.method, k);
    if (ImGui::IsItemHovered() && expected)
        ImGui::SetTooltip("%s: %s", ki->key, expected);
    ImGui::PopID();
    return changed;
}

// The method combo and its knobs; true when either changed.
static bool method_widgets(const char *label, cao_desc *d, float radius)
{
    bool changed = false;
    ImGui::PushID(label);
    const cao_method_info *cur = cao_method_info_of(d->method);
    if (ImGui::BeginCombo(label, cur ? cur->name : "?")) {
        for (int i = 1; i < CAO_METHOD_COUNT_; i++) {
            const cao_method_info *mi = cao_method_info_of((cao_method)i);
            if (!mi)
                continue;
            if (ImGui::Selectable(mi->name, mi == cur) && mi != cur) {
                cao_desc fresh = {};
                fresh.method = mi->method; // its knobs at their defaults
                *d = fresh;
                changed = true;
            }
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("%s", mi->summary);
        }
        ImGui::EndCombo();
    }
    cur = cao_method_info_of(d->method);
    for (int k = 0; cur && k < CAO_KNOB_COUNT_; k++)
        if (cur->knobs & (1u << k))
            if (knob_widget(d, radius, (cao_knob)k))
                changed = true;
    ImGui::PopID();
    return changed;
}

// The diverging map of view_diverge.frag (blue - grey - red), its legend.
static void legend(float range, const char *lo, const char *hi)
{
    const ImU32 blue = IM_COL32(59, 76, 192, 255),
                mid = IM_COL32(221, 221, 221, 255),
                red = IM_COL32(180, 4, 38, 255);
    ImVec2 p = ImGui::GetCursorScreenPos();
    float w = ImGui::GetContentRegionAvail().x, h = 12.0f;
    ImDrawList *dl = ImGui::GetWindowDrawList();
    dl->AddRectFilledMultiColor(p, ImVec2(p.x + w / 2, p.y + h), blue, mid, mid,
                                blue);
    dl->AddRectFilledMultiColor(ImVec2(p.x + w / 2, p.y),
                                ImVec2(p.x + w, p.y + h), mid, red, red, mid);
    ImGui::Dummy(ImVec2(w, h));
    ImGui::Text("%+.3g %s", -(double)range, lo);
    ImGui::SameLine(w / 2 - 4);
    ImGui::TextUnformatted("0");
    char right[64];
    snprintf(right, sizeof right, "%s %+.3g", hi, (double)range);
    ImGui::SameLine(w - ImGui::CalcTextSize(right).x);
    ImGui::TextUnformatted(right);
}

static unsigned display_widgets(ui_model *m)
{
    static const char *const names[UI_DISPLAY_COUNT_] = {
        "shaded", "AO only", "kappa1 (false colour)", "kappa2 (false colour)",
        "signed error AO - reference"};
    unsigned changed = 0;
    if (ImGui::Combo("display", &m->display, names, UI_DISPLAY_COUNT_))
        changed |= UI_CHANGED_DISPLAY;
    if (m->display == UI_DISPLAY_K1 || m->display == UI_DISPLAY_K2) {
        if (ImGui::SliderFloat("|kappa| range", &m->curv_range,
                               0.05f / m->radius, 40.0f / m->radius, "%.3g",
                               ImGuiSliderFlags_Logarithmic))
            changed |= UI_CHANGED_DISPLAY;
        legend(m->curv_range, "convex", "concave");
    } else if (m->display == UI_DISPLAY_ERROR) {
        if (ImGui::SliderFloat("|error| range", &m->err_range, 0.01f, 1.0f,
                               "%.3f", ImGuiSliderFlags_Logarithmic))
            changed |= UI_CHANGED_DISPLAY;
        legend(m->err_range, "darker", "lighter");
    }
    return changed;
}

static unsigned error_widgets(ui_model *m)
{
    unsigned changed = 0;
    ui_error *e = &m->error;
    if (ImGui::Checkbox("live error vs reference", &e->on))
        changed |= UI_CHANGED_ERROR;
    if (!e->on)
        return changed;
    if (e->progress >= 0)
        ImGui::ProgressBar((float)e->progress, ImVec2(-1, 0));
    ImGui::TextWrapped("%s", e->status);
    if (e->have) {
        ImGui::Text("RMSE %.4f  edge band %.4f%s", e->rmse[0], e->edge[0],
                    m->split ? "  (left)" : "");
        if (m->split)
            ImGui::Text("RMSE %.4f  edge band %.4f  (right)", e->rmse[1],
                        e->edge[1]);
    }
    return changed;
}

static unsigned path_widgets(ui_path *p)
{
    unsigned changed = 0;
    if (!p->has)
        return 0;
    if (ImGui::Button(p->playing ? "pause (P)" : "play (P)")) {
        p->playing = !p->playing;
        changed |= UI_CHANGED_PATH;
    }
    ImGui::SameLine();
    if (ImGui::SliderFloat("path s", &p->t, 0.0f, p->duration, "%.2f"))
        changed |= UI_CHANGED_PATH;
    ImGui::Separator();
    return changed;
}

unsigned ui_frame(ui_model *m)
{
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    unsigned changed = 0;
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("curvao");

    if (method_widgets(m->split ? "left" : "method", &m->desc, m->radius))
        changed |= UI_CHANGED_METHOD;
    if (ImGui::SliderFloat("R", &m->radius, m->radius_lo, m->radius_hi, "%.4f",
                           ImGuiSliderFlags_Logarithmic))
        changed |= UI_CHANGED_RADIUS;
    ImGui::Separator();
    changed |= path_widgets(&m->path);
    if (ImGui::Checkbox("split compare", &m->split))
        changed |= UI_CHANGED_SPLIT;
    if (m->split) {
        if (method_widgets("right", &m->desc_b, m->radius))
            changed |= UI_CHANGED_SPLIT;
        if (ImGui::SliderFloat("divider", &m->divider, 0.0f, 1.0f, "%.2f"))
            changed |= UI_CHANGED_DISPLAY;
    }
    ImGui::Separator();
    changed |= display_widgets(m);
    ImGui::Separator();
    changed |= error_widgets(m);
    ImGui::Separator();
    ImGui::Text("AO pass %.2f ms (median, last 30)", m->ao_ms);
    ImGui::Text("%.1f fps   AO runs %d   G-buffer draws %d", m->fps, m->ao_runs,
                m->gbuf_runs);
    if (ImGui::Button("save (F12 / S)"))
        changed |= UI_SAVE;
    if (m->message && m->message[0])
        ImGui::TextWrapped("%s", m->message);
    ImGui::End();
    ImGui::Render();
    return changed;
}

void ui_draw(void)
{
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}
