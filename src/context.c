/*
 * Context life cycle, initial GL state (GL 1.1 spec, chapter 6.2 tables),
 * the per-thread current context, and error recording (spec 2.5).
 */
#include "context.h"

#include <stdlib.h>
#include <string.h>

#include "api/api.h"
#include "math/matrix.h"
#include "raster/pool.h"

static _Thread_local struct hgl_context *current_ctx;

struct hgl_context *hgl_current(void)
{
    return current_ctx;
}

void hgl_set_current(struct hgl_context *ctx)
{
    current_ctx = ctx;
}

void hgl_error(struct hgl_context *ctx, GLenum err)
{
    if (ctx->error == GL_NO_ERROR)
        ctx->error = err;
}

static bool stack_init(struct hgl_matrix_stack *s, int max_depth)
{
    s->m = calloc((size_t)max_depth, sizeof *s->m);
    if (!s->m)
        return false;
    s->max_depth = max_depth;
    s->depth = 1;
    hgl_mat_identity(s->m[0]);
    return true;
}

bool hgl_context_init(struct hgl_context *ctx, int depth_bits)
{
    memset(ctx, 0, sizeof *ctx);
    hgl_fb_init(&ctx->fb, depth_bits);
    if (!stack_init(&ctx->stacks[0], HGL_MAX_MODELVIEW_DEPTH) ||
        !stack_init(&ctx->stacks[1], HGL_MAX_PROJECTION_DEPTH) ||
        !stack_init(&ctx->stacks[2], HGL_MAX_TEXTURE_DEPTH)) {
        hgl_context_fini(ctx);
        return false;
    }
    ctx->error = GL_NO_ERROR;
    ctx->user_y_up = true;
    ctx->dither = true;
    ctx->cull_mode = GL_BACK;
    ctx->front_face = GL_CCW;
    ctx->shade_model = GL_SMOOTH;
    ctx->depth_func = GL_LESS;
    ctx->depth_mask = GL_TRUE;
    for (int i = 0; i < 4; i++)
        ctx->color_mask[i] = GL_TRUE;
    ctx->clear_depth = 1.0;
    ctx->point_size = ctx->line_width = 1.0f;
    ctx->polygon_mode[0] = ctx->polygon_mode[1] = GL_FILL;
    ctx->current_edge_flag = GL_TRUE;
    ctx->current_index = ctx->raster_index = 1.0f;
    ctx->draw_buffer = ctx->read_buffer = GL_FRONT; /* single-buffered (spec 4.2.1) */
    ctx->index_writemask = 0xFFFFFFFFu;
    ctx->index_array.type = GL_FLOAT;
    ctx->raster_valid = true;
    ctx->raster_pos[3] = 1.0;
    for (int i = 0; i < 4; i++) {
        ctx->raster_color[i] = 1.0f;
        ctx->transfer_scale[i] = 1.0f;
    }
    ctx->raster_texcoord[3] = 1.0f;
    ctx->zoom[0] = ctx->zoom[1] = 1.0f;
    ctx->transfer_depth_scale = 1.0f;
    ctx->transfer_identity = true;
    ctx->render_mode = GL_RENDER;
    ctx->line_stipple_factor = 1;
    ctx->line_stipple_pattern = 0xFFFF;
    memset(ctx->stipple_mask, 0xFF, sizeof ctx->stipple_mask);
    for (int i = 0; i < HGL_PIXEL_MAPS; i++)
        ctx->pixel_map_size[i] = 1; /* one entry, 0 (spec table 6.16) */
    ctx->alpha_func = GL_ALWAYS;
    ctx->fog_mode = GL_EXP;
    ctx->fog_density = 1.0f;
    ctx->fog_end = 1.0f;
    ctx->stencil_func = GL_ALWAYS;
    ctx->stencil_fail = ctx->stencil_zfail = ctx->stencil_zpass = GL_KEEP;
    ctx->stencil_value_mask = ctx->stencil_writemask = 0xffffffffu;
    ctx->blend_src = GL_ONE;
    ctx->blend_dst = GL_ZERO;
    ctx->blend_equation = GL_FUNC_ADD;
    ctx->logic_op = GL_COPY;
    ctx->depth_range[0] = 0.0;
    ctx->depth_range[1] = 1.0;
    ctx->hint_perspective = ctx->hint_point_smooth = ctx->hint_line_smooth =
        ctx->hint_polygon_smooth = ctx->hint_fog = GL_DONT_CARE;
    ctx->pack.alignment = ctx->unpack.alignment = 4;
    ctx->matrix_mode = GL_MODELVIEW;
    ctx->mvp_dirty = true;
    ctx->normal_matrix_dirty = true;
    hgl_lighting_init(ctx);
    hgl_eval_init(ctx);
    for (int i = 0; i < 4; i++)
        ctx->current_color[i] = 1.0f;
    ctx->current_texcoord[3] = 1.0f;
    ctx->current_normal[2] = 1.0f;
    ctx->vertex_array = (struct hgl_array){.size = 4, .type = GL_FLOAT};
    ctx->color_array = (struct hgl_array){.size = 4, .type = GL_FLOAT};
    ctx->texcoord_array = (struct hgl_array){.size = 4, .type = GL_FLOAT};
    ctx->normal_array = (struct hgl_array){.size = 3, .type = GL_FLOAT};
    ctx->edge_flag_array = (struct hgl_array){.size = 1, .type = GL_UNSIGNED_BYTE};

    for (int i = 0; i < 2; i++) {
        GLenum target = i ? GL_TEXTURE_2D : GL_TEXTURE_1D;
        hgl_texture_init(&ctx->default_texture[i], 0, target);
        hgl_texture_init(&ctx->proxy_texture[i], 0, target);
        ctx->bound_texture[i] = &ctx->default_texture[i];
    }
    ctx->next_texture_name = 1;
    ctx->texenv_mode = GL_MODULATE;
    for (int i = 0; i < 4; i++) {
        ctx->texgen[i].mode = GL_EYE_LINEAR;
        /* s: (1,0,0,0), t: (0,1,0,0), r and q: 0 (spec table 6.14) */
        if (i < 2) {
            ctx->texgen[i].object_plane[i] = 1.0;
            ctx->texgen[i].eye_plane[i] = 1.0;
        }
    }
    return true;
}

void hgl_context_fini(struct hgl_context *ctx)
{
    free(ctx->attrib_stack);
    free(ctx->client_attrib_stack);
    ctx->attrib_stack = NULL;
    ctx->client_attrib_stack = NULL;
    hgl_textures_fini(ctx);
    hgl_dl_fini(ctx);
    hgl_eval_fini(ctx);
    free(ctx->accum);
    ctx->accum = NULL;
    free(ctx->feedback_scratch);
    ctx->feedback_scratch = NULL;
    for (int i = 0; i < 2; i++)
        hgl_texture_free_images(&ctx->default_texture[i]);
    hgl_fb_free(&ctx->fb);
    for (int i = 0; i < 3; i++) {
        free(ctx->stacks[i].m);
        ctx->stacks[i].m = NULL;
    }
    hgl_pool_destroy(ctx->pool);
    ctx->pool = NULL;
    free(ctx->verts);
    free(ctx->elem_slot);
    free(ctx->elem_remap);
    free(ctx->elem_seen);
    free(ctx->rverts);
    free(ctx->batch_idx);
    hgl_free_bins(ctx);
    free(ctx->poly_idx);
    ctx->poly_idx = NULL;
    ctx->verts = NULL;
    ctx->rverts = NULL;
    ctx->batch_idx = NULL;
}

double *hgl_current_matrix(struct hgl_context *ctx)
{
    int i = ctx->matrix_mode == GL_MODELVIEW ? 0 : ctx->matrix_mode == GL_PROJECTION ? 1 : 2;
    struct hgl_matrix_stack *s = &ctx->stacks[i];
    return s->m[s->depth - 1];
}
